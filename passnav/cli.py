"""The ``passnav`` command line: thin Typer commands over the library.

Each command parses its options, calls a library function and renders the result with rich.
A :class:`~passnav.core.errors.PassnavError` (bad input) is printed as one line and exits with 2.

The consoles print text literally (``markup=False``): a path or hint such as
``pip install "passnav[export]"`` is never read as rich markup; colour comes from
:class:`rich.text.Text` styles only.
"""

from __future__ import annotations

import os
import sys
from importlib import resources
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table
from rich.text import Text
from typer.core import TyperCommand

from passnav.core.errors import PassnavError
from passnav.core.files import read_yaml
from passnav.core.models import load_model

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    no_args_is_help=True,
    help="passnav: train and test a vision-only drone pilot that flies narrow passages.",
)
levels_app = typer.Typer(no_args_is_help=True, help="Inspect and validate level directories.")
app.add_typer(levels_app, name="levels")
# Tables stay readable when output goes to a file or pipe (rich would assume 80 columns).
_WIDTH = None if sys.stdout.isatty() else int(os.environ.get("COLUMNS", 120))
# markup=False: user text (paths, error hints like passnav[export]) prints as it is.
console = Console(width=_WIDTH, markup=False)
err_console = Console(stderr=True, width=_WIDTH, markup=False)


def styled(*parts: str | tuple[str, str]) -> Text:
    """Literal text with styled pieces: ``styled(("done", "green"), f": {path}")``."""
    return Text.assemble(*parts)


def print_error(message: object) -> None:
    """``error: MESSAGE`` on stderr, one line, the message printed literally."""
    err_console.print(styled(("error:", "bold red"), " ", str(message)), soft_wrap=True)


def fail(message: str, code: int = 2) -> None:
    print_error(message)
    raise typer.Exit(code)


def refuse_existing_reports(out: Optional[Path], force: bool) -> None:
    """Before any work: stop if ``--out OUT`` would replace OUT.json, OUT.csv or
    OUT_difficulty.png (no --force)."""
    from passnav.core.files import report_path

    if out is None or force:
        return
    for suffix in (".json", ".csv", "_difficulty.png"):
        if report_path(out, suffix).exists():
            fail(f"--out {out}: {report_path(out, suffix)} exists; pass --force to replace it")


def ensure_levels(paths) -> None:
    """Generate the shipped level sets among ``paths`` that are missing (first use outside a
    checkout), with a status line; the library would do it silently on first access."""
    from passnav.levels.shipped import cache_root, ensure_shipped, missing_shipped_set

    for p in paths:
        name = missing_shipped_set(p)
        if name is None:
            continue
        with err_console.status(f"first use: generating the shipped level set {name} into "
                                f"{escape(str(cache_root()))}"):
            where = ensure_shipped(name)
        err_console.print(f"generated the shipped level set {name}: {where}", highlight=False)


class OptionalValueCommand(TyperCommand):
    """A command whose options in ``optional_values`` may also be given without a value.

    ``--curriculum`` alone (at the end, or followed by another option) means
    ``--curriculum RECOMMENDED``; Typer's parser has no optional option values, so the default
    is filled in before parsing.
    """

    optional_values: dict[str, str] = {}

    def parse_args(self, ctx, args: list[str]) -> list[str]:
        filled: list[str] = []
        for i, arg in enumerate(args):
            if arg == "--":
                filled.extend(args[i:])
                break
            filled.append(arg)
            if arg in self.optional_values:
                nxt = args[i + 1] if i + 1 < len(args) else None
                if nxt is None or (nxt.startswith("-") and nxt != "-"):
                    filled.append(self.optional_values[arg])
        return super().parse_args(ctx, filled)


#: What ``passnav train --curriculum`` (no value) trains with: the pilot preset's random
#: corridors of the whole space, flown by the DAgger student under the teacher.
RECOMMENDED_CURRICULUM = "random"
CURRICULA = ("ladder", "plr", "random")


class TrainCommand(OptionalValueCommand):
    optional_values = {"--curriculum": RECOMMENDED_CURRICULUM}


def level_table(levels, title: str) -> Table:
    table = Table(title=title)
    for col in ("level", "walls", "shapes", "passage size (m)", "y range (m)", "z range (m)",
                "exit x (m)"):
        table.add_column(col)
    for lvl in levels:
        ps = [w.passage for w in lvl.walls]
        table.add_row(
            lvl.name, str(len(lvl.walls)), "/".join(sorted(lvl.shapes)),
            f"{min(p.size for p in ps):.2f}-{max(p.size for p in ps):.2f}",
            f"{min(p.y for p in ps):+.2f}..{max(p.y for p in ps):+.2f}",
            f"{min(p.z for p in ps):.2f}..{max(p.z for p in ps):.2f}",
            f"{lvl.exit_x:.2f}",
        )
    return table


@app.command()
def generate(
    out: Path = typer.Option(..., "--out", "-o", help="Output directory (a level set)."),
    config: Optional[Path] = typer.Option(None, "--config", "-c",
                                          help="GeneratorConfig YAML; flags override it."),
    shape: Optional[str] = typer.Option(None, help="cube | sphere | mixed (default cube)."),
    count: int = typer.Option(1, help="Number of levels in the set."),
    seed: Optional[int] = typer.Option(None, help="Seed (default 0)."),
    walls: Optional[str] = typer.Option(
        None, help="Walls per level: N, or a range LO-HI drawn per level (default 5)."),
    passage_size: Optional[tuple[float, float]] = typer.Option(
        None, help="Passage size range LO HI, m (default 2 2)."),
    lateral_offset: Optional[tuple[float, float]] = typer.Option(
        None, help="Passage centre y range LO HI, m (default -1.5 1.5)."),
    vertical_offset: Optional[tuple[float, float]] = typer.Option(
        None, help="Passage centre z range around mid-height LO HI, m (default -0.8 0.8)."),
    spacing: Optional[tuple[float, float]] = typer.Option(
        None, help="Wall spacing range LO HI, m (default 4 4)."),
    first_shade: Optional[str] = typer.Option(
        None, help="Shade band of the first wall: dark (default) | light | random; the walls "
        "after it alternate, so a passage reads against the wall behind it."),
    dark_band: Optional[tuple[float, float]] = typer.Option(
        None, help="Gray range of dark walls LO HI, 0..1 (default 0.12 0.32)."),
    light_band: Optional[tuple[float, float]] = typer.Option(
        None, help="Gray range of light walls LO HI, 0..1 (default 0.62 0.85)."),
    corridor_shade: Optional[tuple[float, float]] = typer.Option(
        None, help="Gray range of the corridor shell LO HI, 0..1 (default 0.55 0.55)."),
    force: bool = typer.Option(False, "--force", help="Replace a non-empty output directory."),
    no_map: bool = typer.Option(False, "--no-map", help="Skip drawing map.png."),
) -> None:
    """Generate a set of corridor levels: level.yaml + level.urdf + meshes/*.obj + map.png each.

    Example: passnav generate --shape sphere --count 3 --seed 7 --out /tmp/x
    """
    from passnav.levels.generator import GeneratorConfig
    from passnav.levels.writers import generate_set

    data = read_yaml(config) if config else {}
    if data is not None and not isinstance(data, dict):
        fail(f"{config}: expected a mapping of GeneratorConfig fields")
    data = dict(data or {})
    flags = {"shape": shape, "seed": seed, "walls": walls, "passage_size": passage_size,
             "lateral_offset": lateral_offset, "vertical_offset": vertical_offset,
             "spacing": spacing, "first_shade": first_shade, "dark_band": dark_band,
             "light_band": light_band, "corridor_shade": corridor_shade}
    data.update({k: v for k, v in flags.items() if v is not None})
    cfg = load_model(GeneratorConfig, data, str(config) if config else "generator options")
    with console.status(f"generating {count} level(s)"):
        levels = generate_set(cfg, out, count, force=force, with_map=not no_map)
    console.print(level_table(levels, f"{count} level(s) written to {out} (seed {cfg.seed})"))


@levels_app.command("validate")
def levels_validate(paths: list[Path] = typer.Argument(..., help="Level directories or sets.")):
    """Check levels end to end: schema, meshes, URDF in PyBullet, passage and wall probes."""
    from passnav.levels.model import discover_all
    from passnav.sim.checks import check_level

    ensure_levels(paths)
    dirs = discover_all(paths)
    table = Table(title=f"validated {len(dirs)} level(s)")
    for col in ("level", "result", "checks", "problem"):
        table.add_column(col)
    bad = 0
    for d in dirs:
        r = check_level(d)
        bad += not r.ok
        table.add_row(str(d), Text("ok", "green") if r.ok else Text("FAIL", "red"), str(r.checks),
                      r.problems[0] if r.problems else "")
    console.print(table)
    if bad:
        fail(f"{bad} of {len(dirs)} level(s) failed validation", code=1)


@levels_app.command("build")
def levels_build(
    path: Path = typer.Argument(..., help="A directory holding a hand-written level.yaml."),
    no_map: bool = typer.Option(False, "--no-map", help="Skip drawing map.png."),
):
    """Write level.urdf, meshes/*.obj and map.png for a hand-written level.yaml (in place)."""
    from passnav.levels.writers import build_level_files

    level = build_level_files(path, with_map=not no_map)
    console.print(level_table([level], f"built {path}"))


@levels_app.command("show")
def levels_show(path: Path = typer.Argument(..., help="A level directory or a level set.")):
    """Print a level (or set) summary and where its map image is."""
    from passnav.levels.model import MAP_FILE, discover_levels, load_level

    ensure_levels([path])
    levels = [load_level(d) for d in discover_levels(path)]
    console.print(level_table(levels, str(path)))
    for lvl in levels:
        m = lvl.root / MAP_FILE
        console.print(f"{lvl.name}: map {m if m.exists() else '(none: generated with --no-map)'}")


@app.command("train", cls=TrainCommand)
def train_cmd(
    config: Optional[Path] = typer.Option(None, "--config", "-c",
                                          help="Run YAML (ppo:, levels:, n_envs:, env:)."),
    preset: Optional[str] = typer.Option(
        None, help="Base settings: paper (Table 1 exactly) | fast (paper with lr 3e-4, 10 "
        "epochs) | pilot (the shipped pilot's recipe: DAgger from the scripted teacher, 80k "
        "steps on whole-space corridors) | pilot_ppo (PPO from reward: PLR, fast, action std "
        "e^-1, reward x 1, 200k steps) | offpolicy_shared_cnn (paper with the first Table 2 "
        "SAC/TD3/DDPG settings, which did not learn). Default: paper; pilot with --curriculum "
        "(alone or random); pilot_ppo with --curriculum plr|ladder."),
    stack: Optional[int] = typer.Option(None, help="Frames in the stack, 1-5 (paper: 3)."),
    steps: Optional[int] = typer.Option(None, help="Total env steps (paper: 100000)."),
    seed: Optional[int] = typer.Option(None, help="Seed (paper: 2024)."),
    levels: Optional[list[Path]] = typer.Option(None, help="Level dirs/sets (repeatable)."),
    envs: Optional[int] = typer.Option(None, help="Parallel envs (subprocesses when > 1)."),
    out: Path = typer.Option(Path("runs/paper"), "--out", "-o", help="Run directory."),
    resume: bool = typer.Option(False, "--resume", help="Continue the run in --out."),
    progress: bool = typer.Option(True, "--progress/--no-progress", help="Progress bar."),
    algo: Optional[str] = typer.Option(
        None, help="ppo (ours, default; learns from reward) | sac | td3 | ddpg "
        "(Stable-Baselines3 baselines, passnav[baselines]) | dagger (imitates the privileged "
        "scripted teacher; learns from no reward); same env, budget and run layout."),
    obs: Optional[str] = typer.Option(
        None, help="Observation: gray (paper) | depth (the depth-sensor baseline) | rgb."),
    curriculum: Optional[str] = typer.Option(
        None, metavar="[ladder|plr|random]",
        help="Train on generated levels. --curriculum alone (or random): the pilot preset, "
        "the shipped pilot's recipe: DAgger, a camera student that learns from the privileged "
        "scripted teacher (not from reward) on random corridors of the whole space. ladder "
        "(difficulty stages, passnav/data/curriculum/ladder.yaml) | plr (prioritized level "
        "replay), or random with --algo ppo, drive PPO, which learns from reward: the "
        "pilot_ppo preset. --levels is then the evaluation set."),
    curriculum_config: Optional[Path] = typer.Option(
        None, help="YAML for the scheduler: a ladder (stages:, window:, ...), PLR settings "
        "(buffer_size:, temperature:, ...) or, for random, a generator config."),
    init: Optional[Path] = typer.Option(
        None, help="PPO fine-tuning: start from this policy file (e.g. a DAgger student); "
        "its weights, log_std reset to ppo.log_std_init. See ppo.critic_warmup_updates and "
        "ppo.anchor_coef."),
) -> None:
    """Train a pilot. Flags override the YAML, the YAML overrides the preset.

    Default: the paper's PPO (Table 1) on --levels; it learns from reward.

    --curriculum (alone, or random): the shipped pilot's recipe, DAgger. A
    camera student imitates the privileged scripted teacher on random
    corridors of the whole space; it learns from the teacher, not from reward.
    metrics.csv has a row per round.

    --curriculum plr|ladder: PPO on levels chosen by that scheduler; its stage
    or replay buffer is shown, logged (cur_* columns) and resumed.

    --init POLICY: PPO from a student (fine-tuning from reward).

    Writes config.yaml, metrics.csv, checkpoints/{last,best,final}.pt and
    training_curves.png into --out. --resume continues an interrupted run
    (even a killed one) from checkpoints/last.pt, with the same step count,
    optimiser and RNG state.
    """
    from passnav.rl.ppo import TrainingDiverged
    from passnav.training.config import (
        CURRICULUM_PRESET,
        PPO_CURRICULUM_PRESET,
        resolve_config,
        resolve_resume_config,
    )
    from passnav.training.train import train

    overrides = {"ppo.total_timesteps": steps, "ppo.seed": seed, "env.frame_stack": stack,
                 "n_envs": envs, "levels": [str(p) for p in levels] if levels else None,
                 "algo": algo, "env.obs_mode": obs, "init": str(init) if init else None}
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
        if preset is None:
            dagger = curriculum == "random" and algo in (None, "dagger")
            preset = ("paper" if curriculum is None else CURRICULUM_PRESET if dagger
                      else PPO_CURRICULUM_PRESET)
        cfg = resolve_config(preset, config, overrides)
    else:  # the run's own config, with any options (only --steps may differ) on top
        cfg = resolve_resume_config(out, config, overrides) if config or overrides else None
    if cfg is not None:
        ensure_levels(cfg.levels)
        if cfg.init is not None and not resume:
            from passnav.rl.checkpoint import load_policy

            load_policy(cfg.init)  # a missing or foreign file fails here, in one line
    try:
        result = train(cfg, out, resume=resume, progress=progress)
    except TrainingDiverged as exc:
        fail(f"training stopped: {exc} (the last good checkpoint is kept in {out}/checkpoints)")
    console.print(styled(("done", "green"), f": {result.global_step} steps in {result.updates} "
                  f"updates; final checkpoint {result.final_checkpoint}; curves "
                  f"{out}/training_curves.png"))


#: The default pilot of demo, eval, robustness / noise-test and export: the `pilot` preset's
#: (DAgger) pilot of the seed with the median result of its 3 (docs/results.md, "A camera
#: pilot taught by a privileged teacher"). The paper preset's pilot ships beside it; the
#: earlier PPO pilot (plr_reward1_s2024) stays in the package too.
DEFAULT_POLICY_NAME = "dagger_s2025"
PAPER_POLICY_NAME = "paper_s2024"


def shipped_policy(name: str = DEFAULT_POLICY_NAME) -> Path:
    """A shipped pilot's policy file, package data inside the installed package."""
    return Path(str(resources.files("passnav") / "data" / "policies" / name / "policy.pt"))


DEFAULT_POLICY = shipped_policy()
PAPER_POLICY = shipped_policy(PAPER_POLICY_NAME)
POLICY_HELP = (f"Checkpoint or policy file (default: the shipped {DEFAULT_POLICY_NAME} pilot, "
               f"the pilot preset's; the paper preset's: policies/{PAPER_POLICY_NAME}).")
#: The shipped level sets: the checkout's levels/NAME, else generated into the user cache on
#: first use (passnav.levels.shipped).
SHIPPED_SETS = ("levels/main", "levels/gen1", "levels/gen2")
WIND_HELP = "Wind gusts: peak acceleration in m/s^2 (0: off; 1.0 in the pilot's tests)."
TILT_HELP = ("Camera roll per lateral acceleration, rad per m/s^2 (0: off; 0.1 is about a "
             "quadrotor's small-angle roll a/g).")


def disturbance_overrides(wind: float, tilt: float) -> dict:
    """Env overrides for --wind / --tilt (empty when both are 0); exits 2 on a negative."""
    for name, value in (("--wind", wind), ("--tilt", tilt)):
        if value < 0:
            fail(f"{name} must be >= 0, got {value}")
    gusts = {"wind_accel": wind} if wind else {}
    roll = {"camera_tilt_gain": tilt} if tilt else {}
    return {"disturbances": {**gusts, **roll}} if wind or tilt else {}


@app.command("eval")
def eval_cmd(
    levels: list[Path] = typer.Option([Path(p) for p in SHIPPED_SETS],
                                      help="Level dirs/sets (repeatable)."),
    policy: Path = typer.Option(DEFAULT_POLICY, help=POLICY_HELP, show_default=False),
    sets: int = typer.Option(10, min=1, help="Sets of episodes (paper: 25)."),
    episodes: int = typer.Option(100, min=1, help="Episodes per set (paper: 100)."),
    seed: int = typer.Option(0, help="Seed of episode k is seed + k."),
    stochastic: bool = typer.Option(False, "--stochastic", help="Sample actions."),
    workers: int = typer.Option(os.cpu_count() or 1, min=1, help="Worker processes."),
    noise: float = typer.Option(0.0, help="Image-noise strength in [0, 1]."),
    wind: float = typer.Option(0.0, help=WIND_HELP),
    tilt: float = typer.Option(0.0, help=TILT_HELP),
    max_steps: Optional[str] = typer.Option(
        None, "--max-steps", help="Episode step limit: N, or auto (from each corridor's "
        "length, for corridors longer than the policy trained on); default: the policy's "
        "training env."),
    flight: str = typer.Option(
        "trained", help="Physics: trained (the policy's training env; pilots trained before "
        "2026-12-15 fly 240 Hz, Euler gain) | current (today's default: 40 Hz, exact gain)."),
    out: Optional[Path] = typer.Option(None, help="Write OUT.json and OUT.csv."),
    force: bool = typer.Option(False, "--force", help="Replace existing OUT.json/OUT.csv."),
    precision: str = typer.Option(
        "float32", help="The policy's forward pass: float32 (as trained) | float64 (the same "
        "episodes on any CPU, measured; ~5 % slower)."),
    by: Optional[list[str]] = typer.Option(
        None, "--by", help="Also print success by difficulty: passage | spacing | walls | "
        "offset (repeatable). The JSON has all four; --out also draws OUT_difficulty.png."),
    video: Optional[Path] = typer.Option(None, help="Also record one episode per level dir "
                                         "as an animated GIF (camera view beside chase view)."),
) -> None:
    """Evaluate a policy on level sets: length, reward, success, collision (mean ± std over sets).

    Example: passnav eval --levels levels/main --levels levels/gen1 --sets 25 --episodes 100
    """
    from rich.progress import Progress

    from passnav.evaluation.evaluate import EvalRequest, check_policy_matches, evaluate, fmt, write_reports
    from passnav.evaluation.policies import PolicySpec

    refuse_existing_reports(out, force)
    if not 0.0 <= noise <= 1.0:
        fail(f"--noise must be within [0, 1], got {noise}")
    overrides: dict = {"noise": {"strength": noise}} if noise else {}
    overrides.update(disturbance_overrides(wind, tilt))
    if max_steps is not None:
        if max_steps != "auto" and not (max_steps.isdigit() and int(max_steps) > 0):
            fail(f"--max-steps: expected a positive number or auto, got {max_steps!r}")
        overrides["max_steps"] = None if max_steps == "auto" else int(max_steps)
    if flight not in ("trained", "current"):
        fail(f"--flight: expected trained or current, got {flight!r}")
    if precision not in ("float32", "float64"):
        fail(f"--precision: expected float32 or float64, got {precision!r}")
    from passnav.evaluation.difficulty import MEASURES

    for measure in by or []:
        if measure not in MEASURES:
            fail(f"--by: expected one of {', '.join(MEASURES)}, got {measure!r}")
    if flight == "current":
        from passnav.sim.drone import DroneConfig

        now = DroneConfig()
        overrides["drone"] = {"physics_hz": now.physics_hz, "response": now.response}
    env = check_policy_matches(str(policy), overrides)
    ensure_levels(levels)
    summaries = []
    with Progress(console=err_console, transient=True) as bar:
        for lv in levels:
            task = bar.add_task(escape(str(lv)), total=sets * episodes)
            req = EvalRequest(PolicySpec(checkpoint=str(policy), precision=precision), str(lv),
                              sets, episodes, seed, stochastic, workers, env)
            summary, _ = evaluate(req, progress=lambda n, t=task: bar.advance(t, n))
            summaries.append(summary)
    table = Table(title=f"{policy} · {sets}×{episodes} episodes · "
                        f"{'stochastic' if stochastic else 'deterministic'}"
                        + (f" · noise {noise:g}" if noise else "")
                        + (f" · wind {wind:g}" if wind else "")
                        + (f" · tilt {tilt:g}" if tilt else "")
                        + (" · current flight" if flight == "current" else "")
                        + (" · float64" if precision == "float64" else ""))
    for col in ("levels", "avg length", "avg reward", "success", "collision", "timeout"):
        table.add_column(col)
    for s in summaries:
        table.add_row(s["levels"], fmt(s["length"], 1), fmt(s["reward"], 1), fmt(s["success"]),
                      fmt(s["collision"]), fmt(s["timeout"]))
    console.print(table)
    for measure in by or []:
        console.print(difficulty_table(measure, summaries))
    if video:
        from passnav.evaluation.video import record_video

        for i, lv in enumerate(levels):
            path = video if len(levels) == 1 else video.with_name(f"{video.stem}_{i}{video.suffix}")
            rec = record_video(PolicySpec(checkpoint=str(policy)), str(lv), env, path, seed=seed)
            console.print(f"wrote {rec['video']} ({rec['frames']} frames, {rec['episodes']})")
    if out:
        meta = {"policy": str(policy), "sets": sets, "episodes": episodes, "seed": seed,
                "stochastic": stochastic, "noise": noise, "wind": wind, "tilt": tilt,
                "flight": flight, "drone": env.get("drone"), "precision": precision,
                "command": " ".join(sys.argv)}
        from passnav.core.files import report_path
        from passnav.evaluation.difficulty import plot_by_difficulty

        for p in write_reports(summaries, out, meta):
            console.print(f"wrote {p}")
        png = plot_by_difficulty([(s["levels"], s["by_difficulty"]) for s in summaries],
                                 report_path(out, "_difficulty.png"))
        console.print(f"wrote {png}")


def difficulty_table(measure: str, summaries: list[dict]) -> Table:
    """Success per bin of ``measure`` (rows), one column per evaluated level set."""
    from passnav.evaluation.difficulty import TITLES, bin_labels

    table = Table(title=f"success by {TITLES[measure]} (corridors in brackets)")
    table.add_column(measure)
    for s in summaries:
        table.add_column(escape(s["levels"]))
    for b in bin_labels([s["by_difficulty"] for s in summaries], measure):
        cells = []
        for s in summaries:
            row = next((r for r in s["by_difficulty"][measure] if r["bin"] == b), None)
            cells.append("–" if row is None else f"{row['success']:.3f} ({row['corridors']})")
        table.add_row(b, *cells)
    return table


@app.command()
def robustness(
    noise: list[float] = typer.Option([0.05, 0.10, 0.15], help="Noise strengths (repeatable)."),
    levels: Path = typer.Option(Path("levels/main"), help="Level dir or set."),
    policy: Path = typer.Option(DEFAULT_POLICY, help=POLICY_HELP, show_default=False),
    sets: int = typer.Option(10, min=1, help="Sets of episodes (paper: 10)."),
    episodes: int = typer.Option(100, min=1, help="Episodes per set (paper: 100)."),
    seed: int = typer.Option(0, help="Seed of episode k is seed + k."),
    workers: int = typer.Option(os.cpu_count() or 1, min=1, help="Worker processes."),
    wind: float = typer.Option(0.0, help=WIND_HELP),
    tilt: float = typer.Option(0.0, help=TILT_HELP),
    out: Path = typer.Option(Path("runs/robustness"), help="Folder for tables and figures."),
) -> None:
    """Evaluate under image noise (Table 4) and draw the action distributions (Figs. 12-14).

    Also available as `passnav noise-test` (the same command). Example:
    passnav robustness --noise 0.05 --noise 0.1 --noise 0.15
    """
    from rich.progress import Progress

    from passnav.core.files import atomic_write_bytes
    from passnav.evaluation.evaluate import check_policy_matches, fmt, write_reports
    from passnav.evaluation.plots import action_gaussians_png, action_histograms_png, noise_summary_png
    from passnav.evaluation.policies import PolicySpec
    from passnav.evaluation.robustness import robustness as run_robustness

    bad = [s for s in noise if not 0.0 <= s <= 1.0]
    if bad:
        fail(f"--noise must be within [0, 1], got {bad[0]}")
    env = check_policy_matches(str(policy), disturbance_overrides(wind, tilt))
    ensure_levels([levels])
    with Progress(console=err_console, transient=True) as bar:
        task = bar.add_task("robustness", total=len(noise) * sets * episodes)
        summaries, actions = run_robustness(PolicySpec(checkpoint=str(policy)), str(levels),
                                            noise, env, sets, episodes, seed, workers,
                                            progress=lambda n: bar.advance(task, n))
    table = Table(title=f"{policy} on {levels} · {sets}×{episodes} episodes per noise level")
    for col in ("noise", "avg length", "avg reward", "success", "collision"):
        table.add_column(col)
    for s in summaries:
        table.add_row(f"{s['noise']:.0%}", fmt(s["length"], 1), fmt(s["reward"], 1),
                      fmt(s["success"]), fmt(s["collision"]))
    console.print(table)
    meta = {"policy": str(policy), "levels": str(levels), "sets": sets, "episodes": episodes,
            "seed": seed, "wind": wind, "tilt": tilt, "command": " ".join(sys.argv)}
    written = write_reports(summaries, out / "robustness", meta)
    for name, png in (("action_gaussians.png", action_gaussians_png(actions)),
                      ("action_histograms.png", action_histograms_png(actions)),
                      ("noise_summary.png", noise_summary_png(summaries))):
        atomic_write_bytes(out / name, png)
        written.append(out / name)
    console.print("wrote " + ", ".join(map(str, written)))


# The design names the image-noise sweep `passnav noise-test`: the same function, two names.
app.command("noise-test", short_help="The image-noise sweep (Table 4) and action "
            "distributions: the same command as `passnav robustness`.",
            help=robustness.__doc__.replace(
    "Also available as `passnav noise-test` (the same command)", "Also available as "
    "`passnav robustness` (the same command)"))(robustness)


def _sweep_config(config: Path, backend: Optional[str], address: Optional[str],
                  workers: Optional[int]):
    from passnav.studies.sweep import load_sweep_config

    cfg = load_sweep_config(config)
    update = {"backend": backend, "address": address, "workers": workers}
    update = {k: v for k, v in update.items() if v is not None}
    if "backend" in update and update["backend"] not in ("local", "ray"):
        fail(f"--backend: expected local or ray, got {update['backend']!r}")
    return cfg.model_copy(update=update)


def _run_sweep_with_progress(cfg, out: Path):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from passnav.studies.sweep import expand, run_sweep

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


@app.command("sweep")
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
    OUT/sweep.json and OUT/sweep.csv. Exit code 1 if any run failed twice.
    """
    cfg = _sweep_config(config, backend, address, workers)
    results, failed = _run_sweep_with_progress(cfg, out)
    console.print(styled(("done", "green"), f": {len(results) - len(failed)}/{len(results)} "
                  f"runs ok; {out}/sweep.csv"))
    if failed:
        raise typer.Exit(1)


@app.command("compare")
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
    from passnav.studies.compare import aggregate, plot_curves, write_table

    cfg = _sweep_config(config, backend, address, workers)
    results, failed = _run_sweep_with_progress(cfg, out)
    table = aggregate(results)
    _, csv_path, md = write_table(table, out / "compare")
    plot_curves(results, out / "compare_curves.png")
    console.print(md.read_text())
    console.print(styled(("done", "green"), f": {csv_path}, {out}/compare_curves.png"))
    if failed:
        raise typer.Exit(1)


@app.command()
def bench(
    stacks: list[int] = typer.Option([1, 2, 3, 4, 5], "--stack", help="Stack sizes (repeatable)."),
    calls: int = typer.Option(1000, min=10, help="Inference calls per stack (median)."),
    decisions: int = typer.Option(300, min=10, help="Env+policy steps for decisions/s."),
    device: str = typer.Option("cpu", help="cpu or cuda."),
    out: Optional[Path] = typer.Option(None, help="Write OUT.json and OUT.csv."),
    force: bool = typer.Option(False, "--force", help="Replace existing OUT.json/OUT.csv."),
) -> None:
    """Computational cost per stack size: inference ms, decisions/s, parameters, memory."""
    import json

    from passnav.core.files import atomic_write_bytes, report_path
    from passnav.evaluation.bench import PAPER, bench_stack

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
    table = Table(title=f"cost per stack size on {device} (median of {calls} calls, batch 1)")
    for col in ("stack", "params", "paper params", "torch ms", "ONNX ms", "decisions/s",
                "memory MB"):
        table.add_column(col)
    for r in rows:
        table.add_row(str(r["stack"]), f"{r['params']:,}", f"{PAPER[r['stack']]['params']:,}",
                      f"{r['inference_ms']:.3f}", f"{r.get('onnx_ms', float('nan')):.3f}",
                      f"{r['decisions_per_s']:.1f}", f"{r['memory_mb']:.2f}")
    console.print(table)
    console.print("paper (GTX 960M, 3-stack): 20.55 ms, 16.58 decisions/s, 12.95 MB VRAM")
    if out:
        import csv
        import io

        atomic_write_bytes(report_path(out, ".json"), json.dumps(
            {"command": " ".join(sys.argv), "rows": rows, "paper": PAPER}, indent=2).encode())
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=sorted({k for r in rows for k in r}))
        w.writeheader()
        w.writerows(rows)
        atomic_write_bytes(report_path(out, ".csv"), buf.getvalue().encode())
        console.print(f"wrote {report_path(out, '.json')}, {report_path(out, '.csv')}")


@app.command()
def export(
    policy: Path = typer.Option(DEFAULT_POLICY, help=POLICY_HELP, show_default=False),
    onnx: Path = typer.Option(..., "--onnx", help="Output .onnx file (the deterministic actor)."),
) -> None:
    """Export the actor (observation -> mean action) as ONNX for onboard deployment."""
    from passnav.evaluation.export import export_onnx

    console.print(f"wrote {export_onnx(policy, onnx)}")


@app.command()
def plot(run_dir: Path = typer.Argument(..., help="A run directory with metrics.csv.")) -> None:
    """Redraw training_curves.png of a run from its metrics.csv."""
    from passnav.training.curves import plot_training_curves

    metrics = run_dir / "metrics.csv"
    if not metrics.is_file():
        fail(f"{metrics}: file not found (not a run directory)")
    console.print(f"wrote {plot_training_curves(metrics, run_dir / 'training_curves.png')}")


@app.command()
def demo(
    out: Path = typer.Option(Path("runs/demo"), "--out", "-o", help="Where the demo writes."),
    force: bool = typer.Option(False, "--force", help="Replace a previous demo output."),
    episodes: int = typer.Option(20, min=1, help="Episodes flown per level set."),
):
    """The main job on the shipped defaults: generate and validate the default levels, then fly
    the shipped policy on main, gen1 and gen2 and record a GIF of one episode."""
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
    bad = [r for r in map(check_level, dirs) if not r.ok]
    for r in bad:
        err_console.print(f"{r.path}: {r.problems[0]}")
    if bad:
        fail(f"{len(bad)} of {len(dirs)} levels failed validation", code=1)
    console.print(styled((f"all {len(dirs)} levels valid", "green"), " (generated + shipped "
                  f"main/gen1/gen2); map: {levels[0].root / 'map.png'}"))
    if not DEFAULT_POLICY.is_file():
        console.print(f"no shipped policy at {DEFAULT_POLICY}; train one with `passnav train`")
        return
    from passnav.evaluation.evaluate import EvalRequest, check_policy_matches, evaluate, fmt
    from passnav.evaluation.policies import PolicySpec
    from passnav.evaluation.video import record_video

    spec = PolicySpec(checkpoint=str(DEFAULT_POLICY))
    env = check_policy_matches(str(DEFAULT_POLICY), {})
    table = Table(title=f"shipped policy {DEFAULT_POLICY.parent.name}: 1 set of {episodes} "
                  "episodes")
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


def main() -> None:
    try:
        app()
    except PassnavError as exc:
        print_error(exc)
        sys.exit(2)


if __name__ == "__main__":
    main()
