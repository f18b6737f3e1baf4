"""``passnav analyze failures | corridors | bearings | student | speed | envelope``: the
analyses of :mod:`passnav.analysis`, each flying its episodes through the rollout layer and
writing a JSON, a CSV and a figure."""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape
from rich.table import Table

from passnav.cli.common import (
    GUST_HELP,
    WIND_HELP,
    analyze_app,
    check_body,
    command_line,
    console,
    ensure_levels,
    err_console,
    fail,
)
from passnav.sim.bodies import body_names

BODY_HELP = (f"The body flown, one of {', '.join(body_names())} (default: the policy's own; "
             "another: zero-shot).")


@contextmanager
def progress_bar(label: str, total: int) -> Iterator:
    """A transient progress bar on stderr; yields ``advance(n)``."""
    from rich.progress import Progress

    with Progress(console=err_console, transient=True) as bar:
        task = bar.add_task(escape(label), total=total)
        yield lambda n: bar.advance(task, n)


def write_json(out: Path, data: dict) -> None:
    from passnav.core.files import atomic_write_bytes

    atomic_write_bytes(out, json.dumps(data, indent=1).encode())
    console.print(f"wrote {out}")


def write_beside(out: Path, files: dict[str, bytes]) -> None:
    """Each ``{suffix: bytes}`` of ``files`` as ``out`` with that suffix, atomically."""
    from passnav.core.files import atomic_write_bytes

    for suffix, data in files.items():
        atomic_write_bytes(out.with_suffix(suffix), data)
        console.print(f"wrote {out.with_suffix(suffix)}")


# the options the per-episode analyses share (failures, corridors)
POLICY = typer.Argument(..., metavar="POLICY", help="A checkpoint or policy file.")
LEVELS = typer.Argument(..., metavar="LEVELS", help="A level set.")
DRONE = typer.Option(None, metavar="BODY", help=BODY_HELP, show_default=False)
WIND = typer.Option(0.0, help=WIND_HELP)
GUST = typer.Option(0.0, metavar="M/S", help=GUST_HELP)
MAX_STEPS = typer.Option(None, "--max-steps", metavar="N|auto",
                         help="Episode step limit: N, or auto (as passnav eval's).")


@analyze_app.command("failures", short_help="Where and how a pilot fails, per episode.")
def failures(
    policy: Path = POLICY,
    levels: str = LEVELS,
    drone: Optional[str] = DRONE,
    wind: float = WIND,
    gust: float = GUST,
    teacher: bool = typer.Option(False, "--teacher", help="Fly the policy's recorded teacher "
                                 "(its dagger.teacher) instead, on the same episodes."),
    max_steps: Optional[str] = MAX_STEPS,
    episodes: int = typer.Option(300, min=1, metavar="N", help="Episodes (episode k: seed k)."),
    out: Optional[Path] = typer.Option(None, metavar="F.json",
                                       help="Write the failures and the summary as JSON, a "
                                       "row per failure as F.csv and F.png beside it."),
) -> None:
    """Where and how a pilot fails on a body: per failed episode the wall, its passage, the
    bearing it had to steer for, how far off the centre it hit, and how tilted.

    It flies the episodes of passnav eval (deterministic, episode k reset with seed k, the
    policy's training env with --drone, --wind, --gust on top). See passnav.analysis.failures
    for every field.

    Example: passnav analyze failures POLICY levels/heldout --gust 8 --max-steps auto
    """
    from passnav.analysis import failures as fa
    from passnav.core.files import shown_path, table_csv

    ensure_levels([levels])
    with progress_bar(f"{'teacher' if teacher else 'pilot'} on {levels}", episodes) as advance:
        got = fa.fly_failures(str(policy), levels, episodes, drone, wind, gust, teacher,
                              max_steps, progress=advance)
    for f in got["failures"]:
        console.print(
            f"ep {f['episode']:3d} {f['level']}: {f['where']}, wall {f['wall']}/{f['walls']} "
            f"{f['shape']} {f['opening']} m, {f['distance_to_wall_m']} m before it "
            f"({f['past_previous_wall_m']} m past the last), shift {f['shift_m']}, "
            f"bearing {f['bearing_deg']} deg, off centre {f['off_centre_m']} (margin "
            f"{f['margin_m']}), tilt {f['tilt_deg']} (last 2 s max {f['tail_max_tilt_deg']})",
            soft_wrap=True)
    console.print(json.dumps(got["summary"]), soft_wrap=True, highlight=False)
    if out is not None:
        meta = {"policy": shown_path(policy), "levels": shown_path(levels), "drone": drone,
                "wind": wind, "gust_speed": gust, "teacher": teacher, "max_steps": max_steps,
                "episodes": episodes, "seed": 0, "stochastic": False,
                "command": command_line()}
        write_json(out, {**meta, **got})
        who = "its teacher" if teacher else shown_path(policy)
        write_beside(out, {".csv": table_csv(fa.rows(got)),
                           ".png": fa.plot(got, f"{who} on {levels}")})


@analyze_app.command("corridors", short_help="Success per corridor, and the wall it fails at.")
def corridors(
    policy: Path = POLICY,
    levels: str = LEVELS,
    drone: Optional[str] = DRONE,
    wind: float = WIND,
    gust: float = GUST,
    max_steps: Optional[str] = MAX_STEPS,
    episodes: int = typer.Option(200, min=1, metavar="N", help="Episodes (episode k: seed k)."),
    workers: int = typer.Option(1, min=1, metavar="N", help="Processes flying them."),
    out: Optional[Path] = typer.Option(None, metavar="F.json", help="Write the corridors as "
                                       "JSON, F.csv and F.png beside it."),
) -> None:
    """Where a pilot fails, corridor by corridor: success on each corridor, the wall each
    failed episode ended at, and each wall's shift and bearing from the previous passage.

    It flies the episodes of passnav eval (deterministic, episode k reset with seed k).
    See passnav.analysis.corridors.

    Example: passnav analyze corridors POLICY levels/heldout_wide --max-steps auto
    --out runs/corridors.json
    """
    from passnav.analysis import corridors as co
    from passnav.core.files import shown_path, table_csv

    ensure_levels([levels])
    with progress_bar(f"pilot on {levels}", episodes) as advance:
        rows = co.per_corridor(str(policy), levels, episodes, workers, drone, wind, gust,
                               max_steps, progress=advance)
    table = Table(title=f"{shown_path(policy)} on {levels}: {episodes} episodes")
    for col in ("corridor", "walls", "episodes", "success", "failed at wall"):
        table.add_column(col, justify="left" if col == "corridor" else "right")
    for r in rows:
        table.add_row(r["level"], str(r["walls"]), str(r["episodes"]), f"{r['success']:.2f}",
                      " ".join(f"{k}:{n}" for k, n in r["failed_at_wall"].items()) or "-")
    console.print(table)
    if out is not None:
        meta = {"policy": shown_path(policy), "levels": shown_path(levels), "drone": drone,
                "wind": wind, "gust_speed": gust, "max_steps": max_steps,
                "episodes": episodes, "seed": 0, "stochastic": False,
                "command": command_line()}
        write_json(out, {"meta": meta, "levels": rows})
        write_beside(out, {".csv": table_csv(rows),
                           ".png": co.plot(rows, f"{shown_path(policy)} on {levels}")})


def named_sets(items: list[str]) -> dict[str, str]:
    """``NAME=LEVELS`` items as ``{NAME: LEVELS}`` (one-line errors)."""
    sets: dict[str, str] = {}
    for item in items:
        name, sep, levels = item.partition("=")
        if not sep or not name or not levels:
            fail(f"--set {item!r}: expected NAME=LEVELS")
        if name in sets:
            fail(f"--set {item!r}: the name {name!r} is given twice")
        sets[name] = levels
    return sets


@analyze_app.command("bearings", short_help="Failure rate per transition, by bearing.")
def bearings(
    policy: Path = typer.Argument(..., metavar="POLICY", help="A checkpoint or policy file."),
    sets: list[str] = typer.Option(..., "--set", metavar="NAME=LEVELS",
                                   help="A named level set (repeatable: fresh=..., own=...)."),
    per_corridor: int = typer.Option(1, "--episodes-per-corridor", min=1, metavar="N",
                                     help="Episodes flown on each corridor."),
    out: Optional[Path] = typer.Option(None, metavar="DIR/NAME", help="Write NAME.json, "
                                       ".csv, .md, .png and NAME_transitions.csv."),
) -> None:
    """A pilot's failure rate per passage transition, by the bearing to the next passage at
    the previous slab's exit: fresh corridors against its own training corridors.

    Each set's corridors are flown in order (corridor k in episode k, seed k), deterministic,
    calm, with each corridor's own step limit, in the policy's training env. See
    passnav.analysis.bearings for the definitions.

    Example: passnav analyze bearings RUN/checkpoints/final.pt --set fresh=levels/heldout_wide
    --set own=RUN/levels/train --out docs/data/wide_space/bearing/NAME
    """
    from passnav.analysis import bearings as bf
    from passnav.core.files import shown_path
    from passnav.levels.model import discover_levels

    named = named_sets(sets)
    ensure_levels(named.values())
    corridors = {name: len(discover_levels(levels)) for name, levels in named.items()}
    by_set = {}
    for name, levels in named.items():
        with progress_bar(f"{name}: {levels}", corridors[name] * per_corridor) as advance:
            by_set[name] = bf.fly_set(str(policy), levels, per_corridor, progress=advance)
    rows = bf.table(by_set)
    table = Table(title=f"{shown_path(policy)}: failures per transition, by bearing")
    for col in ("set", "bearing (deg)", "failed", "flown", "failure rate"):
        table.add_column(col, justify="left" if col == "set" else "right")
    for r in rows:
        table.add_row(r["set"], r["bearing_deg"], str(r["failed"]), str(r["flown"]),
                      "–" if r["failure_rate"] is None else f"{r['failure_rate']:.4f}")
    console.print(table)
    if out is not None:
        meta = {"policy": shown_path(policy),
                "sets": {name: shown_path(levels) for name, levels in named.items()},
                "episodes_per_corridor": per_corridor, "max_steps": "auto",
                "stochastic": False, "command": command_line()}
        title = f"{Path(policy).parent.parent.name}: failures per transition, by bearing"
        for p in bf.write(out, meta, by_set, title):
            console.print(f"wrote {p}")


@analyze_app.command("student", short_help="A DAgger student against its teacher, by phase.")
def student(
    run: Path = typer.Argument(..., metavar="RUN",
                               help="A DAgger run folder (its checkpoints/final.pt)."),
    fresh: str = typer.Argument(..., metavar="FRESH",
                                help="Fresh corridors (never the run's own)."),
    episodes: int = typer.Option(120, min=1, metavar="N",
                                 help="Episodes on each of the two sets."),
    out: Optional[Path] = typer.Option(None, metavar="F.json", help="Write both summaries "
                                       "as JSON, the table as F.csv and F.png beside it."),
) -> None:
    """Where a DAgger student's action departs from its teacher's label: the error by flight
    phase (approach, near, in next slab, passed slab, blend), on the run's own training
    corridors (RUN/levels/train) against fresh ones.

    Episode k flies corridor k mod n with reset seed k, calm, each corridor's own step limit.
    Per phase: states, mean squared error, its share of the error, lateral RMS of error and
    label, and the gain (the student's lateral action's slope on the label's).

    Example: passnav analyze student runs/wide/runs/s2024 levels/heldout_wide
    """
    from passnav.analysis import student as st
    from passnav.core.files import shown_path, table_csv
    from passnav.levels.model import discover_levels

    ensure_levels([fresh])
    st.run_checkpoint(run)  # before any flight: a folder that is no DAgger run, no corridors
    discover_levels(run / "levels" / "train")
    discover_levels(fresh)
    result = {}
    for name, levels in (("own", run / "levels" / "train"), ("fresh", fresh)):
        with progress_bar(f"{name}: {levels}", episodes) as advance:
            result[name] = st.summary(st.fly(run, levels, episodes, progress=advance))
    table = Table(title=f"{run}: the student against its teacher, {episodes} episodes a set")
    for col in ("set", "phase", "states", "mse", "of the error", "lateral error",
                "lateral label", "gain"):
        table.add_column(col, justify="left" if col in ("set", "phase") else "right")
    for name, phases in result.items():
        for ph, r in phases.items():
            table.add_row(name, ph, str(r["states"]), f"{r['mse']:.4f}",
                          f"{r['share_of_error']:.2f}", f"{r['lateral_error_rms']:.3f}",
                          f"{r['lateral_label_rms']:.3f}", f"{r['gain']:.2f}")
    console.print(table)
    if out is not None:
        meta = {"run": shown_path(run), "fresh": shown_path(fresh), "episodes": episodes,
                "command": command_line()}
        write_json(out, {**meta, **result})
        title = f"{shown_path(run)}: the student against its teacher"
        write_beside(out, {".csv": table_csv(st.table(result)), ".png": st.plot(result, title)})


@analyze_app.command("speed", short_help="The teacher's flyability at speed scale K.")
def speed(
    ks: Optional[list[float]] = typer.Option(None, "--k", metavar="K", show_default=False,
                                             help="Speed scales (repeatable; default 1 2 4)."),
    bodies: Optional[list[str]] = typer.Option(None, "--body", metavar="BODY",
                                               show_default=False,
                                               help="Bodies (repeatable; default: each)."),
    episodes: int = typer.Option(300, min=1, metavar="N",
                                 help="Episodes a cell (episode k: seed k)."),
    sets: int = typer.Option(3, min=1, metavar="N", help="Sets the episodes are split into."),
    closing_time: float = typer.Option(1.5, "--closing-time", metavar="S",
                                       help="The teacher's closing time at K = 1, s "
                                       "(flown as this / K)."),
    out: Path = typer.Option(Path("runs/analyze_speed"), metavar="DIR",
                             help="Where causes.csv, causes.json, flyability.png go."),
    force: bool = typer.Option(False, "--force", help="Replace causes.* already in --out."),
) -> None:
    """The teacher's flyability at speed scale K, and why it fails where it does.

    It flies the dagger_pilot preset's scripted teacher on each body, on levels/main and
    levels/heldout, calm and with wind 1.0 (the episodes of passnav eval --teacher). A
    failure at K > 1 of an episode flown at K = 1 is put down to the tilt limit, saturation
    or lag (in its last 4 actions); one that fails at K = 1 too is geometry. See
    passnav.analysis.speed.

    Example: passnav analyze speed --body quadrotor --k 4 --closing-time 4.0 --out DIR
    """
    from passnav.analysis import speed as sf

    taken = [p for p in sf.output_paths(out) if p.exists()]
    if taken and not force:
        fail(f"--out {out}: {taken[0]} exists; pass --force to replace it")
    ks = sorted(set(ks or [1.0, 2.0, 4.0]))
    for k in ks:
        if not 0 < k <= 8:
            fail(f"--k: expected a speed scale K in (0, 8], got {k:g}")
    for body in bodies or []:
        check_body(body, "--body")
    if sets > episodes:
        fail(f"--sets {sets}: more sets than --episodes {episodes}")
    bodies = tuple(dict.fromkeys(bodies or sf.BODIES))
    teacher_cfg = {**sf.TEACHER, "closing_time": closing_time}
    ensure_levels(sf.LEVEL_SETS)
    with progress_bar("teacher", sf.episodes_flown(ks, episodes, bodies)) as advance:
        rows = sf.table(ks, episodes, sets, teacher_cfg, bodies, progress=advance)
    table = Table(title=f"the teacher at speed scale K: success over {sets} sets of "
                  f"{episodes} episodes")
    for col in ("body", "K", "wind", "levels", "success", "failed", *sf.CAUSES):
        table.add_column(col, justify="left" if col in ("body", "levels") else "right")
    for r in rows:
        table.add_row(r["body"], f"{r['k']:g}", f"{r['wind']:g}", r["levels"],
                      f"{r['success_mean']:.3f} ± {r['success_std']:.3f}", str(r["failed"]),
                      *(str(r[c]) for c in sf.CAUSES))
    console.print(table)
    for p in sf.write(out, rows, ks, teacher_cfg, command_line()):
        console.print(f"wrote {p}")


@analyze_app.command("envelope", short_help="Where the teacher flies: opening x spacing.")
def envelope(
    sizes: Optional[list[float]] = typer.Option(None, "--size", metavar="M",
                                                show_default=False, help="Passage openings, "
                                                "m (repeatable; default 0.6 to 2.4)."),
    spacings: Optional[list[float]] = typer.Option(None, "--spacing", metavar="M",
                                                   show_default=False, help="Wall spacings, "
                                                   "m (repeatable; default 1.3 to 6)."),
    corridors: int = typer.Option(20, min=1, metavar="N", help="Corridors a cell."),
    walls: tuple[int, int] = typer.Option((1, 15), metavar="LO HI",
                                          help="Walls drawn per corridor."),
    seed: int = typer.Option(50_000, help="Seed of cell k's corridors: seed + k."),
    drone: str = typer.Option("sphere", metavar="BODY", help="The body, one of "
                              f"{', '.join(body_names())}."),
    wind: float = typer.Option(1.0, help="Wind gust peak when disturbed, m/s^2."),
    tilt: Optional[float] = typer.Option(None, show_default=False, help="Camera tilt gain "
                                         "when disturbed (default 0.1; the quadrotor: 0)."),
    closing_time: float = typer.Option(1.5, "--closing-time", metavar="S",
                                       help="Teacher: seconds to close the offset."),
    lookahead: str = typer.Option("blend", metavar="next|blend|corner",
                                  help="Teacher: its target after a wall is passed."),
    blend_distance: float = typer.Option(1.0, "--blend-distance", metavar="M",
                                         help="Teacher: metres of the blend."),
    out: Optional[Path] = typer.Option(None, metavar="F.json", help="Write every cell as "
                                       "JSON."),
    figure: Optional[Path] = typer.Option(None, metavar="F.png", help="Draw the grid, calm "
                                          "beside disturbed."),
) -> None:
    """The scripted teacher's envelope: where it flies every corridor, over a grid of
    passage opening x wall spacing.

    Each cell flies --corridors corridors (cube and sphere in turn, --walls walls, passages
    anywhere, no bound on the shift between them, from passnav generate's stream) once
    calm and once with --wind and --tilt. Where the teacher flies >= 0.99 of both is what
    a camera pilot can be asked to learn (docs/levels.md).

    Example: passnav analyze envelope --out docs/data/envelope/envelope.json --figure
    docs/data/envelope/envelope.png
    """
    import tempfile
    import time

    from passnav.analysis import envelope as te
    from passnav.core.files import atomic_write_bytes
    from passnav.core.models import load_model
    from passnav.teachers import ScriptedTeacher, TeacherConfig

    sizes, spacings = list(sizes or te.SIZES), list(spacings or te.SPACINGS)
    if min(sizes) < te.MIN_OPENING:
        fail(f"--size {min(sizes):g}: below the validation minimum {te.MIN_OPENING} m")
    if min(spacings) <= 0:
        fail(f"--spacing {min(spacings):g}: expected a spacing above 0 m")
    if not 1 <= walls[0] <= walls[1]:
        fail(f"--walls {walls[0]} {walls[1]}: expected 1 <= LO <= HI")
    check_body(drone)
    if tilt is None:  # the camera-tilt stand-in of a body that has one (the sphere)
        from passnav.sim.bodies import body_class

        tilt = 0.1 if body_class(drone).tilt_stand_in else 0.0
    config = load_model(TeacherConfig, {"closing_time": closing_time, "lookahead": lookahead,
                                        "blend_distance": blend_distance}, "teacher options")
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="passnav-envelope-") as tmp, \
            progress_bar("the teacher's envelope", len(sizes) * len(spacings)) as advance:
        def done(row: dict) -> None:
            advance(1)
            console.print(f"size {row['size']:.1f} spacing {row['spacing']:.1f}: calm "
                          f"{row['calm']:.3f} disturbed {row['disturbed']:.3f} "
                          f"({row['corridors']} corridors)")

        cells = te.sweep(sizes, spacings, corridors, walls, seed, ScriptedTeacher(config),
                         wind, tilt, Path(tmp), drone, cell_done=done)
    report = {"command": command_line(), "date": time.strftime("%Y-%m-%d"),
              "seconds": time.perf_counter() - t0, "teacher": config.model_dump(),
              "drone": drone, "wind": wind, "tilt": tilt, "walls": list(walls),
              "cells": cells}
    if out:
        write_json(out, report)
    if figure:
        atomic_write_bytes(figure, te.plot(cells, sizes, spacings))
        console.print(f"wrote {figure}")
