"""``passnav generate`` and ``passnav levels validate|check|build|show``."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.table import Table
from rich.text import Text

from passnav.cli.common import (
    app,
    check_body,
    console,
    ensure_levels,
    err_console,
    fail,
    level_table,
    levels_app,
)
from passnav.core.errors import PassnavError
from passnav.core.files import read_yaml
from passnav.core.models import load_model
from passnav.sim.bodies import body_names


@app.command(short_help="Generate a level set (YAML, URDF, meshes, map).")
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
        None, metavar="LO HI", help="Passage size range, m (default 2 2)."),
    lateral_offset: Optional[tuple[float, float]] = typer.Option(
        None, metavar="LO HI", help="Passage centre y range, m (default -1.5 1.5)."),
    vertical_offset: Optional[tuple[float, float]] = typer.Option(
        None, metavar="LO HI", help="Passage centre z range around mid-height, m (default -0.8 0.8)."),
    spacing: Optional[tuple[float, float]] = typer.Option(
        None, metavar="LO HI", help="Wall spacing range, m (default 4 4)."),
    max_lateral_shift: Optional[str] = typer.Option(
        None, metavar="M|none", help="Largest |dy| between consecutive passages, m, or none "
        "(unbounded; default 1.2)."),
    max_vertical_shift: Optional[str] = typer.Option(
        None, metavar="M|none", help="Largest |dz| between consecutive passages, m, or none "
        "(unbounded; default 0.8)."),
    first_shade: Optional[str] = typer.Option(
        None, help="Shade band of the first wall: dark (default) | light | random; the walls "
        "after it alternate, so a passage reads against the wall behind it."),
    dark_band: Optional[tuple[float, float]] = typer.Option(
        None, metavar="LO HI", help="Gray range of dark walls, 0..1 (default 0.12 0.32)."),
    light_band: Optional[tuple[float, float]] = typer.Option(
        None, metavar="LO HI", help="Gray range of light walls, 0..1 (default 0.62 0.85)."),
    corridor_shade: Optional[tuple[float, float]] = typer.Option(
        None, metavar="LO HI", help="Gray range of the corridor shell, 0..1 (default 0.55 0.55)."),
    force: bool = typer.Option(False, "--force", help="Replace a non-empty output directory."),
    no_map: bool = typer.Option(False, "--no-map", help="Skip drawing map.png."),
    drone: Optional[str] = typer.Option(
        None, help="Also check that this body fits every passage (quadrotor: its arms and "
        "rotors, 0.277 m in the passage plane; the sphere's 0.25 m is always checked).",
        show_default=False),
) -> None:
    """Generate a set of corridor levels: level.yaml + level.urdf + meshes/*.obj + map.png each.

    Example: passnav generate --shape sphere --count 3 --seed 7 --out /tmp/x
    """
    from passnav.levels.generator import GeneratorConfig
    from passnav.levels.shipped import shift_bound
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
    for key, value in (("max_lateral_shift", max_lateral_shift),
                       ("max_vertical_shift", max_vertical_shift)):
        if value is not None:
            try:
                data[key] = shift_bound(value)
            except PassnavError as exc:
                fail(f"--{key.replace('_', '-')}: {exc}")
    cfg = load_model(GeneratorConfig, data, str(config) if config else "generator options")
    with console.status(f"generating {count} level(s)"):
        levels = generate_set(cfg, out, count, force=force, with_map=not no_map,
                              drone_radius=_drone_radius(drone))
    console.print(level_table(levels, f"{count} level(s) written to {out} (seed {cfg.seed})"))


def _drone_radius(drone) -> float | None:
    """The body's size in the passage plane, m (None: the sphere's, the default)."""
    if drone is None:
        return None
    from passnav.sim.drone import DroneConfig

    try:
        return DroneConfig(model=drone).cross_section_radius
    except ValueError:
        fail(f"--drone: expected one of {', '.join(body_names())}, got {drone!r}")


@levels_app.command("validate", short_help="Check levels end to end.")
def levels_validate(
    paths: list[Path] = typer.Argument(..., metavar="PATH...", help="Level directories or sets."),
    drone: Optional[str] = typer.Option(
        None, help="The body the probes have the size of: sphere (default) or quadrotor "
        "(its cross-section in the passage plane).", show_default=False),
):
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
        r = check_level(d, **({} if drone is None else {"drone_radius": _drone_radius(drone)}))
        bad += not r.ok
        table.add_row(str(d), Text("ok", "green") if r.ok else Text("FAIL", "red"), str(r.checks),
                      r.problems[0] if r.problems else "")
    console.print(table)
    if bad:
        fail(f"{bad} of {len(dirs)} level(s) failed validation", code=1)


@levels_app.command("check", short_help="Fly the privileged teacher on levels.")
def levels_check(
    paths: Optional[list[str]] = typer.Argument(None, metavar="PATH...",
                                                help="Level directories or sets.",
                                                show_default=False),
    teacher: bool = typer.Option(False, "--teacher", help="Fly the privileged scripted "
                                 "teacher (the one check today; required)."),
    generator: Optional[Path] = typer.Option(None, metavar="YAML", help="A GeneratorConfig "
                                             "YAML to sample levels from, instead of PATHs."),
    count: int = typer.Option(100, metavar="N", help="Levels to sample (--generator)."),
    seed: int = typer.Option(0, help="Generator seed (--generator)."),
    training: bool = typer.Option(False, "--training", help="Sample the training seed "
                                  "stream (what a training run sees)."),
    starts: int = typer.Option(3, min=1, metavar="N", help="Random starts per level."),
    max_steps: Optional[int] = typer.Option(None, "--max-steps", min=1, metavar="N",
                                            help="Episode step limit (default: each "
                                            "corridor's own, from its length).",
                                            show_default=False),
    closing_time: float = typer.Option(0.5, "--closing-time", metavar="S", help="Teacher: "
                                       "seconds to close the offset (0.5: full gain)."),
    lookahead: str = typer.Option("next", metavar="next|blend|corner",
                                  help="Teacher: its target after a wall is passed."),
    blend_distance: float = typer.Option(1.0, "--blend-distance", metavar="M",
                                         help="Teacher: metres of the blend (--lookahead "
                                         "blend)."),
    angle_gain: Optional[float] = typer.Option(None, "--angle-gain", metavar="C",
                                               help="Teacher: steer by the bearing far "
                                               "from a wall (TeacherConfig.angle_gain).",
                                               show_default=False),
    drone: str = typer.Option("sphere", metavar="BODY", help="The body, one of "
                              f"{', '.join(body_names())} (quadrotor: its camera tilt is its "
                              "own, --tilt must be 0)."),
    wind: float = typer.Option(0.0, help="The legacy push: wind gusts' peak acceleration, "
                               "m/s^2."),
    gust: float = typer.Option(0.0, metavar="M/S", help="Wind gusts' peak air speed, m/s, "
                               "felt through the body's drag (disturbances.gust_speed)."),
    tilt: float = typer.Option(0.0, help="Camera roll per lateral acceleration, rad per "
                               "m/s^2."),
    out: Optional[Path] = typer.Option(None, metavar="F.json", help="Write every flight "
                                       "as JSON."),
):
    """Fly a privileged teacher on levels, so "infeasible" is never mistaken for
    "unlearnable", and a teacher setting is checked before a student learns from it.

    Each level is flown --starts times from random starts. Prints each failed flight and a
    summary; exit 1 when any flight failed. The teacher's defaults are the historical
    full-gain feasibility pilot; --closing-time, --lookahead, --blend-distance and
    --angle-gain choose another (passnav.teachers.TeacherConfig).

    Examples: passnav levels check --teacher levels/heldout;
    passnav levels check --teacher --generator experiments/whole_space/generator.yaml
    --count 200 --training --seed 2024;
    passnav levels check --teacher --drone quadrotor --gust 5 levels/heldout
    """
    import json
    import tempfile
    import time
    from dataclasses import asdict

    from rich.progress import Progress

    from passnav.core.files import atomic_write_bytes, shown_path
    from passnav.core.models import load_model, load_yaml_model
    from passnav.evaluation.evaluate import disturbance_overrides
    from passnav.levels.generator import GeneratorConfig
    from passnav.levels.model import discover_all, load_level
    from passnav.levels.writers import write_sampled
    from passnav.teachers import ScriptedTeacher, TeacherConfig, check_flyable

    if not teacher:
        fail("levels check: name the check: --teacher (fly the privileged teacher on each "
             "level)")
    if bool(paths) == bool(generator):
        fail("levels check: give level directories or --generator" + (", not both" if paths
                                                                       else ""))
    check_body(drone)
    config = load_model(TeacherConfig, {"closing_time": closing_time, "lookahead": lookahead,
                                        "blend_distance": blend_distance,
                                        "angle_gain": angle_gain}, "teacher options")
    env_config = {"max_steps": max_steps, "drone": {"model": drone},
                  **disturbance_overrides(wind, tilt, gust)}
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        if generator:
            cfg = load_yaml_model(GeneratorConfig, generator).model_copy(update={"seed": seed})
            with console.status(f"sampling {count} level(s) from {generator}"):
                levels = write_sampled(cfg, Path(tmp), count, training)
        else:
            ensure_levels(paths)
            levels = [load_level(d) for d in discover_all(paths)]
        with Progress(console=err_console, transient=True) as bar:
            task = bar.add_task("the teacher", total=len(levels) * starts)
            flights = check_flyable(levels, starts, env_config=env_config,
                                    teacher=ScriptedTeacher(config),
                                    progress=lambda n: bar.advance(task, n))
    failed = [f for f in flights if not f.success]
    for f in failed:
        console.print(f"FAILED {f.level}: {f.walls} walls, passed {f.passages}, "
                      f"{'collision' if f.collision else 'time limit'} after {f.steps} steps")
    walls = sorted({f.walls for f in flights})
    console.print(f"{len(flights) - len(failed)}/{len(flights)} scripted flights succeeded on "
                  f"{len(levels)} levels ({walls[0]}-{walls[-1]} walls) in "
                  f"{time.perf_counter() - t0:.0f} s")
    if out:
        source = shown_path(generator) if generator else list(map(shown_path, paths))
        data = {"source": source, "seed": seed, "training_stream": training, "starts": starts,
                "teacher": config.model_dump(), "drone": drone, "wind": wind, "gust": gust,
                "tilt": tilt,
                "levels": len(levels), "succeeded": len(flights) - len(failed),
                "flights": [asdict(f) for f in flights]}
        atomic_write_bytes(out, json.dumps(data, indent=1).encode())
        console.print(f"wrote {out}")
    if failed:
        raise typer.Exit(1)


@levels_app.command("build", short_help="Build meshes and URDF of a level.yaml.")
def levels_build(
    path: Path = typer.Argument(..., help="A directory holding a hand-written level.yaml."),
    no_map: bool = typer.Option(False, "--no-map", help="Skip drawing map.png."),
):
    """Write level.urdf, meshes/*.obj and map.png for a hand-written level.yaml (in place)."""
    from passnav.levels.writers import build_level_files

    level = build_level_files(path, with_map=not no_map)
    console.print(level_table([level], f"built {path}"))


@levels_app.command("show", short_help="Summarise a level or set.")
def levels_show(path: Path = typer.Argument(..., help="A level directory or a level set.")):
    """Print a level (or set) summary and where its map image is."""
    from passnav.levels.model import MAP_FILE, discover_levels, load_level

    ensure_levels([path])
    levels = [load_level(d) for d in discover_levels(path)]
    console.print(level_table(levels, str(path)))
    for lvl in levels:
        m = lvl.root / MAP_FILE
        console.print(f"{lvl.name}: map {m if m.exists() else '(none: generated with --no-map)'}")
