"""``passnav train``, ``sweep``, ``compare`` and ``plot``."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from passnav.cli.common import (
    OptionalValueCommand,
    app,
    console,
    ensure_levels,
    err_console,
    fail,
    styled,
)
from passnav.core.errors import PassnavError
from passnav.sim.bodies import body_names
from passnav.sim.bodies.base import DEFAULT_BODY
from passnav.storage.run_folder import RunFolder
from passnav.training.registry import runner_names

#: What ``passnav train --curriculum`` (no value) trains with: the pilot preset's random
#: corridors of the whole space, flown by the DAgger student under the teacher.
RECOMMENDED_CURRICULUM = "random"
CURRICULA = ("ladder", "plr", "random")
#: ``--preset`` choices: passnav.training.config.TRAIN_PRESETS's names in its order, the
#: registered runners' in the order they register (PPO's, SAC's, DAgger's; a test keeps them
#: equal; the CLI module does not import torch to print its help).
PRESETS = ("paper", "fast", "ppo_plr", "finetune", "offpolicy_shared_cnn", "dagger_pilot",
           "dagger_quad")
#: Old preset names that still load (passnav.rl.migrations.PRESET_ALIASES), with a notice.
OLD_PRESETS = ("pilot", "pilot_ppo")
Preset = Enum("Preset", {name: name for name in (*PRESETS, *OLD_PRESETS)}, type=str)


def _algo(value: Optional[str]) -> Optional[str]:
    """``--algo``: a registered runner (passnav.training.registry.RUNNERS), read when the command
    runs, so a runner registered by a user's code is accepted too."""
    if value is not None and value not in runner_names():
        raise typer.BadParameter(f"{value!r} is not one of {', '.join(runner_names())}")
    return value


Obs = Enum("Obs", {name: name for name in ("gray", "depth", "rgb")}, type=str)


class TrainCommand(OptionalValueCommand):
    optional_values = {"--curriculum": RECOMMENDED_CURRICULUM}


@app.command("train", cls=TrainCommand, short_help="Train a pilot (PPO, DAgger, SB3).")
def train_cmd(
    config: Optional[Path] = typer.Option(
        None, "--config", "-c", metavar="YAML", help="Run YAML; it overrides the preset."),
    preset: Optional[Preset] = typer.Option(
        None, metavar="NAME",
        help=f"Base settings: {', '.join(PRESETS)} (docs/training.md). Default: paper "
        "(on the sphere); dagger_quad with --curriculum alone (dagger_pilot with --drone "
        "sphere); ppo_plr with --curriculum plr|ladder; finetune with --init."),
    stack: Optional[int] = typer.Option(None, metavar="N", help="Frames in the stack, 1-5."),
    steps: Optional[int] = typer.Option(None, metavar="N", help="Total env steps."),
    seed: Optional[int] = typer.Option(None, metavar="N", help="Seed (paper: 2024)."),
    levels: Optional[list[Path]] = typer.Option(
        None, metavar="PATH", help="Level dir or set (repeatable)."),
    envs: Optional[int] = typer.Option(None, metavar="N", help="Parallel envs."),
    out: Path = typer.Option(Path("runs/paper"), "--out", "-o", metavar="DIR",
                             help="Run directory."),
    resume: bool = typer.Option(False, "--resume", help="Continue the run in --out."),
    progress: bool = typer.Option(True, "--progress/--no-progress", help="Progress bar."),
    algo: Optional[str] = typer.Option(
        None, callback=_algo, metavar=f"<{'|'.join(runner_names())}>",
        help="The runner that trains (default ppo); its section of the run YAML holds its "
        "settings (docs/training.md)."),
    obs: Optional[Obs] = typer.Option(
        None,
        help="Camera image (paper: gray)."),
    curriculum: Optional[str] = typer.Option(
        None, metavar="[ladder|plr|random]",
        help="Train on generated levels; alone: random, the DAgger pilot's recipe. --levels "
        "then only evaluates."),
    curriculum_config: Optional[Path] = typer.Option(
        None, metavar="YAML", help="The scheduler's YAML: ladder stages, PLR settings, or "
        "the generator of random."),
    init: Optional[Path] = typer.Option(
        None, metavar="POLICY", help="Fine-tune with PPO from this policy file (a DAgger "
        "student)."),
    drone: Optional[str] = typer.Option(
        None, metavar="BODY", help="The body (env.drone.model): "
        f"{', '.join(body_names())} (default: the preset's; {DEFAULT_BODY} with "
        "--curriculum, the sphere for the paper's and the PPO presets).",
        show_default=False),
    speed: Optional[float] = typer.Option(
        None, "--speed", metavar="K", min=0.125, max=8.0, show_default=False,
        help="Speed scale (env.drone.speed_scale, default 1): speeds times K, each action "
        "0.5/K s, the same path per action."),
    gust: Optional[float] = typer.Option(
        None, metavar="M/S", min=0.0, max=40.0, show_default=False,
        help="Wind gusts while training (env.disturbances.gust_speed): peak air speed in "
        "m/s, felt through the body's drag (default 0: calm)."),
    precision: Optional[str] = typer.Option(
        None, metavar="fp32|bf16", show_default=False,
        help="Arithmetic of the updates (run.precision; default: the preset's): bf16 runs "
        "the forward and loss under bfloat16 autocast, fast on CPUs with AVX512-BF16 or "
        "AMX. Rollouts and evaluation stay fp32."),
) -> None:
    """Train a pilot: flags override the YAML, the YAML overrides the preset.

    By default the paper's PPO (Table 1) on --levels. --curriculum alone is the
    shipped pilot's recipe: DAgger, a camera student taught by the scripted teacher
    on random corridors. --curriculum plr|ladder: PPO on levels a scheduler picks.

    Writes config.yaml, metrics.csv, checkpoints/ and training_curves.png into
    --out; --resume continues a run, even a killed one. Presets, phases and every
    setting: docs/training.md.
    """
    preset, obs = (None if v is None else v.value for v in (preset, obs))
    # the config first, torch later: a bad option, YAML or --out is answered in a second
    from passnav.training.config import resolve_resume_config, resolve_run

    if not resume and out.is_dir() and any(out.iterdir()):  # train() says the same, later
        fail(f"{out} already holds a run; resume it (--resume) or choose another output dir")
    if resume and not RunFolder(out).config.exists():
        fail(f"{RunFolder(out).config}: nothing to resume (no run here; start one without "
             "--resume)")

    overrides = {"run.total_timesteps": steps, "run.seed": seed, "env.frame_stack": stack,
                 "run.n_envs": envs, "levels": [str(p) for p in levels] if levels else None,
                 "algo": algo, "env.obs_mode": obs, "run.init": str(init) if init else None,
                 "env.drone.model": drone, "env.drone.speed_scale": speed,
                 "env.disturbances.gust_speed": gust, "run.precision": precision}
    overrides = {k: v for k, v in overrides.items() if v is not None}
    if curriculum is not None or curriculum_config is not None:
        from passnav.curriculum.config import load_curriculum_file

        if curriculum is None:  # --curriculum-config alone
            fail("--curriculum-config needs --curriculum ladder|plr|random")
        if curriculum not in CURRICULA:
            fail(f"--curriculum: expected one of {', '.join(CURRICULA)} (alone: "
                 f"{RECOMMENDED_CURRICULUM}), got {curriculum!r}")
        overrides["curriculum.kind"] = curriculum
        if curriculum_config is not None:
            section = load_curriculum_file(curriculum, curriculum_config)
            overrides[f"curriculum.{curriculum}"] = section[curriculum]
    if not resume:
        cfg = resolve_run(preset, config, overrides)
    else:  # the run's own config, with any options (only --steps may differ) on top
        cfg = resolve_resume_config(out, config, overrides) if config or overrides else None
    if cfg is not None:
        ensure_levels(cfg.levels)
        if cfg.run.init is not None and not resume:
            from passnav.rl.checkpoint import load_policy

            load_policy(cfg.run.init)  # a missing or foreign file fails here, in one line
    from passnav.algorithms.ppo.learner import TrainingDiverged
    from passnav.training.train import train

    try:
        result = train(cfg, out, resume=resume, progress=progress)
    except TrainingDiverged as exc:
        fail(f"training stopped: {exc} (the last good checkpoint is kept in "
             f"{RunFolder(out).checkpoints})")
    console.print(styled(("done", "green"), f": {result.global_step} steps in {result.updates} "
                  f"updates; final checkpoint {result.final_checkpoint}; curves "
                  f"{RunFolder(out).curves}"))


def _sweep_config(config: Path, backend: Optional[str], address: Optional[str],
                  workers: Optional[int]):
    from passnav.studies.schema import load_sweep_config

    cfg = load_sweep_config(config)
    update = {"backend": backend, "address": address, "workers": workers}
    update = {k: v for k, v in update.items() if v is not None}
    if "backend" in update and update["backend"] not in ("local", "ray"):
        fail(f"--backend: expected local or ray, got {update['backend']!r}")
    return cfg.model_copy(update=update)


def _run_sweep_with_progress(cfg, out: Path):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from passnav.studies.grid import expand
    from passnav.studies.sweep import run_sweep

    total = len(expand(cfg, out))
    with Progress(TextColumn("[bold]sweep"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("{task.fields[last]}"), console=console) as bar:
        task = bar.add_task("sweep", total=total, last="")

        def on_result(r):
            status = "ok" if r["status"] == "ok" else f"[red]failed[/] ({escape(str(r.get('error', '')))})"
            bar.update(task, advance=1, last=f"{escape(str(r['name']))}: {status}")

        results = run_sweep(cfg, out, on_result)
    failed = [r for r in results if r["status"] != "ok"]
    for r in failed:
        err_console.print(styled((f"run {r['name']} failed twice", "red"), f": {r.get('error')}"))
    return results, failed


BACKEND_OPTION = typer.Option(None, help="local (processes here, default) | ray.")
ADDRESS_OPTION = typer.Option(None, help="Ray cluster address (backend ray).")
WORKERS_OPTION = typer.Option(None, min=1, help="Runs at a time (default: one per core).")


@app.command("sweep", short_help="A grid of overrides x seeds, resumable.")
def sweep_cmd(
    config: Path = typer.Option(..., "--config", "-c", help="Sweep YAML (preset:, base:, grid:, "
                                "rows:, seeds:, steps:, eval:, backend:)."),
    out: Path = typer.Option(Path("runs/sweep"), "--out", "-o", help="Sweep directory."),
    backend: Optional[str] = BACKEND_OPTION,
    address: Optional[str] = ADDRESS_OPTION,
    workers: Optional[int] = WORKERS_OPTION,
) -> None:
    """Train and evaluate a grid of config overrides x seeds, locally or on Ray.

    Each run is OUT/runs/NAME_sSEED (complete and resumable); finished runs are skipped on a
    rerun. A failed run is retried once and reported; it never stops the sweep. Writes
    OUT/sweep.json, OUT/sweep.csv and OUT/seeds.{json,csv,md} (per seed, mean and min).
    Exit code 1 if any run failed twice.
    """
    cfg = _sweep_config(config, backend, address, workers)
    results, failed = _run_sweep_with_progress(cfg, out)
    console.print(styled(("done", "green"), f": {len(results) - len(failed)}/{len(results)} "
                  f"runs ok; {out}/sweep.csv, {out}/seeds.md"))
    if failed:
        raise typer.Exit(1)


@app.command("report", short_help="A study's table, or a sweep's seed table.")
def report_cmd(
    target: Path = typer.Argument(..., metavar="STUDY.yaml|SWEEP_DIR",
                                  help="A study YAML with report:, or a sweep's --out."),
    data: Optional[Path] = typer.Option(None, "--data", help="Read the study's run folders "
                                        "from here, and write there (default: its publish)."),
) -> None:
    """Write a study's table and figures, or rewrite a sweep's seed table.

    STUDY.yaml: from its run folders in its publish directory (and the folders its
    report.sources name), write summary.{csv,json,md,png} and curves.png there (every
    seed per test, the mean, the minimum, the bars) and print the table. A YAML of
    publish: and report: alone tabulates other studies' runs. SWEEP_DIR: rewrite
    seeds.{json,csv,md} from sweep.json alone. The same files give the same bytes, so
    a committed table can be checked.
    """
    import json

    if target.is_file():
        from passnav.studies.tables import load_report, write_report

        try:
            spec, publish, conditions, names = load_report(target)
        except PassnavError as exc:
            fail(str(exc))
        folder = data or publish
        if names and not folder.is_dir():
            fail(f"--data {folder}: no such directory (run the study first)")
        try:
            md, written = write_report(spec, folder, conditions, names)
        except PassnavError as exc:
            fail(str(exc))
        typer.echo(md)  # unwrapped: Markdown to paste
        console.print(f"wrote {', '.join(map(str, written))}", markup=False)
        return
    from passnav.studies.compare import seed_table, write_seed_table

    path = target / "sweep.json"
    if not path.is_file():
        fail(f"{path}: no such file (run `passnav sweep --out {target}` first, or name a "
             "study YAML)")
    try:
        results = json.loads(path.read_text())
    except ValueError as exc:
        fail(f"{path}: not JSON ({exc})")
    for written in write_seed_table(seed_table(results), target / "seeds"):
        console.print(f"wrote {written}")


@app.command("compare", short_help="The paper's Table 2: rows x seeds.")
def compare_cmd(
    config: Path = typer.Option(..., "--config", "-c", help="Sweep YAML whose rows: are the "
                                "table rows (e.g. examples/configs/compare_table2.yaml)."),
    out: Path = typer.Option(Path("runs/compare"), "--out", "-o", help="Output directory."),
    backend: Optional[str] = BACKEND_OPTION,
    address: Optional[str] = ADDRESS_OPTION,
    workers: Optional[int] = WORKERS_OPTION,
) -> None:
    """The paper's Table 2: rows (algorithm x stack size) x seeds, trained and evaluated.

    Writes OUT/compare.{csv,json,md} (length, reward, success, collision, final loss as
    mean ± std over seeds) and OUT/compare_curves.png (learning curves, like Fig. 7).
    """
    from passnav.studies.compare import write_comparison

    cfg = _sweep_config(config, backend, address, workers)
    results, failed = _run_sweep_with_progress(cfg, out)
    _, csv_path, md, curves = write_comparison(results, out)
    console.print(md.read_text())
    console.print(styled(("done", "green"), f": {csv_path}, {curves}"))
    if failed:
        raise typer.Exit(1)


@app.command()
def plot(run_dir: Path = typer.Argument(..., help="A run directory with metrics.csv.")) -> None:
    """Redraw training_curves.png of a run from its metrics.csv."""
    from passnav.training.curves import plot_training_curves

    folder = RunFolder(run_dir)
    if not folder.metrics.is_file():
        fail(f"{folder.metrics}: file not found (not a run directory)")
    console.print(f"wrote {plot_training_curves(folder.metrics, folder.curves)}")


@app.command(short_help="Ship the run the seed rule picks as a policy folder.")
def ship(
    paths: list[Path] = typer.Argument(..., metavar="RUN... OUT",
                                       help="The run folder(s) of one recipe, then the "
                                       "policy folder to write ({seed} in it: the seed)."),
    command: Optional[str] = typer.Option(None, "--command", metavar="CMD",
                                          help="The exact command that made the run(s).",
                                          show_default=False),
    pick_only: bool = typer.Option(False, "--pick-only", help="Every path is a run: print "
                                   "the seed rule's figures and its pick, ship nothing."),
) -> None:
    """Package a finished run as a shipped policy: policy.pt (weights, config, meta; no
    optimiser), config.yaml, metrics.csv, training_curves.png and run.json (command,
    machine, wall-clock).

    Given several runs of one recipe (one seed each), it ships the one the seed rule picks
    (passnav.training.selection.pick_run: the best last validation on the runs' own
    validation corridors, never an evaluation set). --pick-only reads only config.yaml and
    metrics.csv, so it runs on published run folders without weights.

    Example: passnav ship runs/pilot/s2024 runs/pilot/s2025 runs/pilot/s2026
    policies/dagger_s{seed} --command "passnav sweep --config experiments/dagger/confirm.yaml
    --out runs/pilot"
    """
    import json

    from passnav.training.config import resolve_resume_config
    from passnav.training.selection import TIE_BREAK_ROUNDS, pick_run, ship_run

    def pick(runs: list[Path]) -> tuple[int, Path]:
        try:
            seed, run, scores = pick_run(runs)
        except ValueError as exc:  # two runs of one seed, a run without a validated round
            fail(str(exc))
        console.print(f"seed  last validation  mean of the last {TIE_BREAK_ROUNDS}")
        for s, (last, tail) in scores.items():
            console.print(f"{s:<6}{last:<17.3f}{tail:.3f}" + ("  <- picked" if s == seed
                                                             else ""))
        return seed, run

    if pick_only:
        pick(paths)
        return
    if len(paths) < 2 or not command:
        fail("ship: give RUN [RUN ...] OUT and --command (or --pick-only RUN ...)")
    *runs, out = paths
    seed, run = pick(runs) if len(runs) > 1 else (resolve_resume_config(runs[0]).run.seed,
                                                  runs[0])
    try:
        out = Path(str(out).format(seed=seed))
    except (KeyError, IndexError, ValueError):
        fail(f"ship: OUT {str(out)!r}: the one field it may hold is {{seed}}")
    info = ship_run(run, out, command)
    console.print(json.dumps(info, indent=2), soft_wrap=True, highlight=False)
