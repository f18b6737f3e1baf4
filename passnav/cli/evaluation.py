"""``passnav eval``, ``robustness`` / ``noise-test``, ``bench``, ``export`` and ``demo``."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from passnav.cli.common import (
    DEFAULT_POLICY,
    DRONE_HELP,
    GUST_HELP,
    POLICY_HELP,
    SHIPPED_SETS,
    SPEED_HELP,
    TILT_HELP,
    WIND_HELP,
    app,
    body_pilot,
    command_line,
    console,
    ensure_levels,
    err_console,
    fail,
    level_table,
    refuse_existing_reports,
    styled,
)
from passnav.cli.tables import (
    Flight,
    Measure,
    Precision,
    bench_table,
    difficulty_table,
    eval_table,
    noise_table,
)


@app.command("eval", short_help="Evaluate a policy on level sets.")
def eval_cmd(
    levels: list[Path] = typer.Option([Path(p) for p in SHIPPED_SETS], metavar="PATH",
                                      help="Level dir or set (repeatable)."),
    policy: list[Path] = typer.Option([], metavar="PATH", show_default=False,
                                      help=POLICY_HELP + " Repeat it for an ensemble: the "
                                      "mean of the pilots' actions."),
    sets: int = typer.Option(10, min=1, help="Sets of episodes (paper: 25)."),
    episodes: int = typer.Option(100, min=1, help="Episodes per set (paper: 100)."),
    seed: int = typer.Option(0, help="Seed of episode k is seed + k."),
    stochastic: bool = typer.Option(False, "--stochastic", help="Sample actions."),
    workers: int = typer.Option(os.cpu_count() or 1, min=1, help="Worker processes."),
    noise: float = typer.Option(0.0, help="Image-noise strength in [0, 1]."),
    gust: float = typer.Option(0.0, metavar="M/S", help=GUST_HELP),
    wind: float = typer.Option(0.0, help=WIND_HELP),
    tilt: float = typer.Option(0.0, help=TILT_HELP),
    drone: Optional[str] = typer.Option(None, metavar="BODY", help=DRONE_HELP,
                                        show_default=False),
    speed: Optional[float] = typer.Option(None, "--speed", metavar="K", help=SPEED_HELP,
                                          show_default=False),
    max_steps: Optional[str] = typer.Option(
        None, "--max-steps", help="Episode step limit: N, or auto (from each corridor's "
        "length, for corridors longer than the policy trained on); default: the policy's "
        "training env."),
    flight: Flight = typer.Option(
        "trained", help="Physics: trained (the policy's training env; pilots trained before "
        "2026-12-15 fly 240 Hz, Euler gain) or current (today's: 40 Hz, exact gain)."),
    out: Optional[Path] = typer.Option(None, help="Write OUT.json and OUT.csv."),
    force: bool = typer.Option(False, "--force", help="Replace existing OUT.json/OUT.csv."),
    precision: Precision = typer.Option(
        "float32", help="The policy's forward pass: float32 (as trained) or float64 (the same "
        "episodes on any CPU, measured; ~5 % slower)."),
    by: Optional[list[Measure]] = typer.Option(
        None, "--by", metavar="MEASURE", help="Also print success by difficulty: passage, "
        "spacing, walls or offset (repeatable). The JSON has all four; --out also draws "
        "OUT_difficulty.png."),
    video: Optional[Path] = typer.Option(None, help="Also record one episode per level dir "
                                         "as an animated GIF (camera view beside chase view)."),
    teacher: bool = typer.Option(False, "--teacher", help="Fly the privileged scripted teacher "
                                 "(the dagger_pilot preset's) instead of a policy."),
) -> None:
    """Evaluate a policy on level sets: length, reward, success, collision (mean ± std over sets).

    Example: passnav eval --levels levels/main --levels levels/gen1 --sets 25 --episodes 100
    """
    from rich.progress import Progress

    from passnav.evaluation.evaluate import (
        EvalRequest,
        body_note,
        check_policy_matches,
        env_overrides,
        evaluate,
        write_reports,
    )
    from passnav.evaluation.policies import PolicySpec

    refuse_existing_reports(out, force)
    flight, precision = flight.value, precision.value
    overrides = env_overrides(noise, wind, tilt, max_steps, flight, drone, speed, gust)
    if teacher:  # it reads the simulator's state: no frames, no sampling
        if policy or stochastic or video:
            fail("--teacher flies alone: give no --policy, --stochastic or --video")
        from passnav.training.config import resolve_config

        spec = PolicySpec(scripted="teacher", teacher=resolve_config(
            "dagger_pilot").dagger.teacher.model_dump())
        env = overrides  # the default env: the teacher trained on nothing
    else:
        policy = policy or [body_pilot(drone)]
        spec = PolicySpec(checkpoint=str(policy[0]), precision=precision,
                          members=tuple(map(str, policy[1:])))
        env = check_policy_matches(spec.checkpoint, overrides)
    body = body_note(None if teacher else spec.checkpoint, env)
    if spec.members and stochastic:  # (evaluate checks the members' frame stack)
        fail("--stochastic: an ensemble flies the mean of its pilots' deterministic actions")
    ensure_levels(levels)
    summaries = []
    with Progress(console=err_console, transient=True) as bar:
        for lv in levels:
            task = bar.add_task(escape(str(lv)), total=sets * episodes)
            req = EvalRequest(spec, str(lv), sets, episodes, seed, stochastic, workers, env)
            summary, _ = evaluate(req, progress=lambda n, t=task: bar.advance(t, n))
            summaries.append(summary)
    console.print(eval_table(spec.label(), sets, episodes, stochastic, noise, wind, tilt,
                             flight, precision, summaries, body["note"], gust))
    for measure in by or []:
        console.print(difficulty_table(measure.value, summaries))
    if video:
        from passnav.evaluation.video import record_video

        for i, lv in enumerate(levels):
            path = video if len(levels) == 1 else video.with_name(f"{video.stem}_{i}{video.suffix}")
            rec = record_video(spec, str(lv), env, path, seed=seed)
            console.print(f"wrote {rec['video']} ({rec['frames']} frames, {rec['episodes']})")
    if out:
        from passnav.core.files import report_path, shown_path

        meta = {"policy": spec.label(), **({"policies": list(map(shown_path, spec.checkpoints))}
                                             if spec.members else {}),
                **({"teacher": spec.teacher} if spec.teacher else {}), "sets": sets,
                "episodes": episodes, "seed": seed,
                "stochastic": stochastic, "noise": noise, "wind": wind, "gust_speed": gust,
                "tilt": tilt, "flight": flight, "drone": env.get("drone"),
                "drone_model": body["model"], "body": body["label"],
                "trained_drone_model": body["trained"],
                **body["speeds"], "precision": precision,
                "command": command_line()}
        from passnav.evaluation.difficulty import plot_by_difficulty

        for p in write_reports(summaries, out, meta):
            console.print(f"wrote {p}")
        png = plot_by_difficulty([(s["levels"], s["by_difficulty"]) for s in summaries],
                                 report_path(out, "_difficulty.png"))
        console.print(f"wrote {png}")


@app.command(short_help="Image-noise sweep (Table 4), action figures.")
def robustness(
    noise: list[float] = typer.Option([0.05, 0.10, 0.15], metavar="S",
                                      help="Noise strength in [0, 1] (repeatable)."),
    levels: Path = typer.Option(Path("levels/main"), help="Level dir or set."),
    policy: Optional[Path] = typer.Option(None, help=POLICY_HELP, show_default=False),
    sets: int = typer.Option(10, min=1, help="Sets of episodes (paper: 10)."),
    episodes: int = typer.Option(100, min=1, help="Episodes per set (paper: 100)."),
    seed: int = typer.Option(0, help="Seed of episode k is seed + k."),
    workers: int = typer.Option(os.cpu_count() or 1, min=1, help="Worker processes."),
    gust: float = typer.Option(0.0, metavar="M/S", help=GUST_HELP),
    wind: float = typer.Option(0.0, help=WIND_HELP),
    tilt: float = typer.Option(0.0, help=TILT_HELP),
    drone: Optional[str] = typer.Option(None, metavar="BODY", help=DRONE_HELP,
                                        show_default=False),
    speed: Optional[float] = typer.Option(None, "--speed", metavar="K", help=SPEED_HELP,
                                          show_default=False),
    out: Path = typer.Option(Path("runs/robustness"), help="Folder for tables and figures."),
) -> None:
    """Evaluate under image noise (Table 4) and draw the action distributions (Figs. 12-14).

    Also available as `passnav noise-test` (the same command). Example:
    passnav robustness --noise 0.05 --noise 0.1 --noise 0.15
    """
    from rich.progress import Progress

    from passnav.core.files import atomic_write_bytes, shown_path
    from passnav.evaluation.evaluate import body_note, check_policy_matches, env_overrides, write_reports
    from passnav.evaluation.plots import action_gaussians_png, action_histograms_png, noise_summary_png
    from passnav.evaluation.policies import PolicySpec
    from passnav.evaluation.robustness import robustness as run_robustness

    bad = [s for s in noise if not 0.0 <= s <= 1.0]
    if bad:
        fail(f"--noise must be within [0, 1], got {bad[0]}")
    policy = policy or body_pilot(drone)
    env = check_policy_matches(str(policy), env_overrides(
        wind=wind, tilt=tilt, drone=drone, speed=speed, gust=gust))
    body = body_note(str(policy), env)
    ensure_levels([levels])
    with Progress(console=err_console, transient=True) as bar:
        task = bar.add_task("robustness", total=len(noise) * sets * episodes)
        summaries, actions = run_robustness(PolicySpec(checkpoint=str(policy)), str(levels),
                                            noise, env, sets, episodes, seed, workers,
                                            progress=lambda n: bar.advance(task, n))
    console.print(noise_table(f"{policy} on {levels} · {sets}×{episodes} episodes per noise "
                              "level" + (f" · {body['note']}" if body["note"] else ""),
                              summaries))
    meta = {"policy": shown_path(policy), "levels": str(levels), "sets": sets, "episodes": episodes,
            "seed": seed, "wind": wind, "gust_speed": gust, "tilt": tilt,
            "drone_model": body["model"], "body": body["label"],
            "trained_drone_model": body["trained"], **body["speeds"],
            "command": command_line()}
    written = write_reports(summaries, out / "robustness", meta)
    for name, png in (("action_gaussians.png", action_gaussians_png(actions)),
                      ("action_histograms.png", action_histograms_png(actions)),
                      ("noise_summary.png", noise_summary_png(summaries))):
        atomic_write_bytes(out / name, png)
        written.append(out / name)
    console.print("wrote " + ", ".join(map(str, written)))


# The design names the image-noise sweep `passnav noise-test`: the same function, two names.
app.command("noise-test", short_help="The same command as robustness.",
            help=robustness.__doc__.replace(
    "Also available as `passnav noise-test` (the same command)", "Also available as "
    "`passnav robustness` (the same command)"))(robustness)


@app.command(short_help="Cost per stack size: ms, decisions/s, memory.")
def bench(
    stacks: list[int] = typer.Option([1, 2, 3, 4, 5], "--stack", metavar="N",
                                     help="Stack size (repeatable)."),
    calls: int = typer.Option(1000, min=10, help="Inference calls per stack (median)."),
    decisions: int = typer.Option(300, min=10, help="Env+policy steps for decisions/s."),
    device: str = typer.Option("cpu", help="cpu or cuda."),
    out: Optional[Path] = typer.Option(None, help="Write OUT.json and OUT.csv."),
    force: bool = typer.Option(False, "--force", help="Replace existing OUT.json/OUT.csv."),
) -> None:
    """Computational cost per stack size: inference ms, decisions/s, parameters, memory."""
    from passnav.evaluation.bench import bench_stack, write_bench

    refuse_existing_reports(out, force)
    if device.startswith("cuda"):
        import torch

        if not torch.cuda.is_available():
            fail("--device cuda: no CUDA device is available here")
    rows = []
    with console.status("benchmarking") as status:
        for k in stacks:
            if not 1 <= k <= 5:
                fail(f"--stack must be within 1-5, got {k}")
            status.update(f"benchmarking stack {k}")
            rows.append(bench_stack(k, calls, decisions, device))
    console.print(bench_table(rows, device, calls))
    console.print("paper (GTX 960M, 3-stack): 20.55 ms, 16.58 decisions/s, 12.95 MB VRAM")
    if out:
        console.print("wrote " + ", ".join(write_bench(rows, out, command_line())))


@app.command(short_help="Export the actor as ONNX.")
def export(
    policy: Path = typer.Option(DEFAULT_POLICY, help=POLICY_HELP, show_default=False),
    onnx: Path = typer.Option(..., "--onnx", help="Output .onnx file (the deterministic actor)."),
) -> None:
    """Export the actor (observation -> mean action) as ONNX for onboard deployment."""
    from passnav.evaluation.export import export_onnx

    console.print(f"wrote {export_onnx(policy, onnx)}")


@app.command(short_help="The main job: levels, the shipped pilot, a GIF.")
def demo(
    out: Path = typer.Option(Path("runs/demo"), "--out", "-o", help="Where the demo writes."),
    force: bool = typer.Option(False, "--force", help="Replace a previous demo output."),
    episodes: int = typer.Option(20, min=1, help="Episodes flown per level set."),
    drone: Optional[str] = typer.Option(None, metavar="BODY", help=DRONE_HELP,
                                        show_default=False),
    speed: Optional[float] = typer.Option(None, "--speed", metavar="K", help=SPEED_HELP,
                                          show_default=False),
    gust: float = typer.Option(0.0, metavar="M/S", help=GUST_HELP),
):
    """The main job on the shipped defaults: generate and validate the default levels, then fly
    the default body (the quadrotor; --drone sphere: the sphere) with its shipped pilot on
    main, gen1 and gen2 and record a GIF of one episode."""
    from passnav.levels.generator import GeneratorConfig
    from passnav.levels.model import discover_all
    from passnav.levels.writers import generate_set
    from passnav.sim.checks import check_level

    cfg = GeneratorConfig()
    with console.status("generating 3 default levels"):
        levels = generate_set(cfg, out / "levels", 3, force=force)
    console.print(level_table(levels, f"default levels written to {out / 'levels'}"))
    ensure_levels(SHIPPED_SETS)
    dirs = discover_all([out / "levels", *SHIPPED_SETS])
    from passnav.evaluation.evaluate import (
        EvalRequest,
        body_note,
        check_policy_matches,
        drone_model,
        env_overrides,
        evaluate,
        fmt,
    )

    # the pilot: the body's own shipped one; the env flown: that pilot's (its body, its K)
    # unless --speed says
    pilot = body_pilot(drone)
    asked = env_overrides(drone=drone, speed=speed, gust=gust)
    env = check_policy_matches(str(pilot), asked) if pilot.is_file() else asked
    size = {}  # the levels are checked for the body flown (the quadrotor is wider)
    from passnav.sim.drone import DroneConfig

    flown = DroneConfig(model=drone_model(env))
    if flown.body.checks_fit:
        size = {"drone_radius": flown.cross_section_radius}
    bad = [r for r in (check_level(d, **size) for d in dirs) if not r.ok]
    for r in bad:
        err_console.print(f"{r.path}: {r.problems[0]}")
    if bad:
        fail(f"{len(bad)} of {len(dirs)} levels failed validation", code=1)
    console.print(styled((f"all {len(dirs)} levels valid", "green"), " (generated + shipped "
                  f"main/gen1/gen2); map: {levels[0].root / 'map.png'}"))
    if not pilot.is_file():
        console.print(f"no shipped policy at {pilot}; train one with `passnav train`")
        return
    from passnav.evaluation.policies import PolicySpec
    from passnav.evaluation.video import record_video

    spec = PolicySpec(checkpoint=str(pilot))
    body = body_note(str(pilot), env)
    console.print(f"body: {body['label']} · pilot: the shipped {pilot.parent.name}")
    from rich.table import Table

    table = Table(title=f"shipped policy {pilot.parent.name}: 1 set of {episodes} "
                  "episodes" + (f" · {body['note']}" if body["note"] else ""))
    for col in ("levels", "avg length", "success", "collision"):
        table.add_column(col)
    with console.status("flying the shipped policy"):
        for lv in SHIPPED_SETS:
            s, eps = evaluate(EvalRequest(spec, lv, sets=1, episodes=episodes, env=env))
            table.add_row(lv, fmt(s["length"], 1), fmt(s["success"]), fmt(s["collision"]))
            if lv == SHIPPED_SETS[0]:  # film the first successful episode (else episode 0)
                shown = next((e.index for e in eps if e.success), 0)
        rec = record_video(spec, SHIPPED_SETS[0], env, out / "demo.gif", seed=shown)
    console.print(table)
    console.print(f"video of one episode: {rec['video']} ({rec['episodes'][0]})")
    console.print("full tables: `passnav eval --sets 25 --episodes 100` (docs/results.md)")
