"""The ``passnav`` command line: thin Typer commands over the library.

Each command parses its options, calls a library function and renders the result with rich.
A :class:`~passnav.config.PassnavError` (bad input) is printed as one line and exits with 2.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from passnav.config import PassnavError, load_model, read_yaml

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    no_args_is_help=True,
    help="passnav: train and test a vision-only drone pilot that flies narrow passages.",
)
levels_app = typer.Typer(no_args_is_help=True, help="Inspect and validate level directories.")
app.add_typer(levels_app, name="levels")
console = Console()
err_console = Console(stderr=True)


def fail(message: str, code: int = 2) -> None:
    err_console.print(f"[bold red]error:[/] {message}", highlight=False, soft_wrap=True)
    raise typer.Exit(code)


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
    walls: Optional[int] = typer.Option(None, help="Walls per level (default 5)."),
    passage_size: Optional[tuple[float, float]] = typer.Option(
        None, help="Passage size range LO HI, m (default 2 2)."),
    lateral_offset: Optional[tuple[float, float]] = typer.Option(
        None, help="Passage centre y range LO HI, m (default -1.5 1.5)."),
    vertical_offset: Optional[tuple[float, float]] = typer.Option(
        None, help="Passage centre z range around mid-height LO HI, m (default -0.8 0.8)."),
    spacing: Optional[tuple[float, float]] = typer.Option(
        None, help="Wall spacing range LO HI, m (default 4 4)."),
    force: bool = typer.Option(False, "--force", help="Replace a non-empty output directory."),
    no_map: bool = typer.Option(False, "--no-map", help="Skip drawing map.png."),
) -> None:
    """Generate a set of corridor levels: level.yaml + level.urdf + meshes/*.obj + map.png each.

    Example: passnav generate --shape sphere --count 3 --seed 7 --out /tmp/x
    """
    from passnav.generator import GeneratorConfig, generate_set

    data = read_yaml(config) if config else {}
    if data is not None and not isinstance(data, dict):
        fail(f"{config}: expected a mapping of GeneratorConfig fields")
    data = dict(data or {})
    flags = {"shape": shape, "seed": seed, "walls": walls, "passage_size": passage_size,
             "lateral_offset": lateral_offset, "vertical_offset": vertical_offset,
             "spacing": spacing}
    data.update({k: v for k, v in flags.items() if v is not None})
    cfg = load_model(GeneratorConfig, data, str(config) if config else "generator options")
    with console.status(f"generating {count} level(s)"):
        levels = generate_set(cfg, out, count, force=force, with_map=not no_map)
    console.print(level_table(levels, f"{count} level(s) written to {out} (seed {cfg.seed})"))


@levels_app.command("validate")
def levels_validate(paths: list[Path] = typer.Argument(..., help="Level directories or sets.")):
    """Check levels end to end: schema, meshes, URDF in PyBullet, passage and wall probes."""
    from passnav.level import discover_all
    from passnav.sim.checks import check_level

    dirs = discover_all(paths)
    table = Table(title=f"validated {len(dirs)} level(s)")
    for col in ("level", "result", "checks", "problem"):
        table.add_column(col)
    bad = 0
    for d in dirs:
        r = check_level(d)
        bad += not r.ok
        table.add_row(str(d), "[green]ok[/]" if r.ok else "[red]FAIL[/]", str(r.checks),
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
    from passnav.generator import build_level_files

    level = build_level_files(path, with_map=not no_map)
    console.print(level_table([level], f"built {path}"))


@levels_app.command("show")
def levels_show(path: Path = typer.Argument(..., help="A level directory or a level set.")):
    """Print a level (or set) summary and where its map image is."""
    from passnav.level import MAP_FILE, discover_levels, load_level

    levels = [load_level(d) for d in discover_levels(path)]
    console.print(level_table(levels, str(path)))
    for lvl in levels:
        m = lvl.root / MAP_FILE
        console.print(f"{lvl.name}: map {m if m.exists() else '(none: generated with --no-map)'}")


@app.command()
def demo(
    out: Path = typer.Option(Path("runs/demo"), "--out", "-o", help="Where the demo writes."),
    force: bool = typer.Option(False, "--force", help="Replace a previous demo output."),
):
    """The main job on the shipped defaults: generate default levels and validate them all."""
    from passnav.generator import GeneratorConfig, generate_set
    from passnav.level import discover_all
    from passnav.sim.checks import check_level

    cfg = GeneratorConfig()
    with console.status("generating 3 default levels"):
        levels = generate_set(cfg, out / "levels", 3, force=force)
    console.print(level_table(levels, f"default levels written to {out / 'levels'}"))
    dirs = discover_all([out / "levels", "levels/main", "levels/gen1", "levels/gen2"])
    bad = [r for r in map(check_level, dirs) if not r.ok]
    for r in bad:
        err_console.print(f"{r.path}: {r.problems[0]}")
    if bad:
        fail(f"{len(bad)} of {len(dirs)} levels failed validation", code=1)
    console.print(f"[green]all {len(dirs)} levels valid[/] (generated + shipped main/gen1/gen2); "
                  f"map: {levels[0].root / 'map.png'}")


def main() -> None:
    try:
        app()
    except PassnavError as exc:
        err_console.print(f"[bold red]error:[/] {exc}", highlight=False, soft_wrap=True)
        sys.exit(2)


if __name__ == "__main__":
    main()
