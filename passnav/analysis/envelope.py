"""The scripted teacher's envelope: where does the privileged pilot fly every corridor?
(``passnav analyze envelope``)

:func:`sweep` covers a grid of passage size x wall spacing (each cell: ``corridors``
corridors with that passage size and spacing, ``walls`` walls drawn per corridor, passages
anywhere in the corridor with no bound on the shift between consecutive ones, cube and
sphere corridors in turn) and flies the teacher once per corridor calm and once with wind
and camera tilt on. The region where the teacher flies >= 0.99 of both is the space a
camera pilot can be asked to learn (docs/levels.md, "The wide space"); elsewhere a failure
is the layout's, not the student's.

Each cell's corridors come from ``passnav generate``'s stream (seed ``seed + cell index``),
never from a training stream. A cell keeps its rates and every failed flight (condition,
corridor, walls, passages passed, collision).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from passnav.core.errors import PassnavError
from passnav.core.figures import figure_png
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.writers import write_level
from passnav.sim.drone import DroneConfig
from passnav.teachers import ScriptedTeacher, check_flyable

#: The drone's diameter plus validation's 0.1 m margin: the narrowest opening a level may have.
MIN_OPENING = 0.6
SIZES = (0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4)
#: Centre-to-centre, m: from the 0.3 m walls' 1 m minimum free gap (1.3 m) up to 6 m.
SPACINGS = (1.3, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0)


def sphere_diameter(opening: float, thickness: float) -> float:
    """The sphere whose hole through a wall of ``thickness`` opens ``opening`` at its faces
    (rounded up to the millimetre, so the opening is never a rounding short of it)."""
    return math.ceil(2000 * math.sqrt((opening / 2) ** 2 + (thickness / 2) ** 2)) / 1000


def cell_config(opening: float, spacing: float, walls: tuple[int, int], seed: int,
                shape: str) -> GeneratorConfig:
    """The generator of one grid cell's ``shape`` corridors: cube passages of edge
    ``opening``, or sphere passages whose hole opens ``opening`` at the wall faces (a sphere
    of that diameter would open less: the cell's measure is the opening, as in ``passnav
    eval --by passage``)."""
    base = GeneratorConfig(shape=shape, walls=walls, spacing=(spacing, spacing),
                           max_lateral_shift=None, max_vertical_shift=None,
                           first_shade="random", seed=seed)
    size = opening if shape == "cube" else sphere_diameter(opening, base.wall_thickness)
    return base.model_copy(update={"passage_size": (size, size)})


def sweep(sizes: Sequence[float], spacings: Sequence[float], corridors: int,
          walls: tuple[int, int], seed: int, teacher: ScriptedTeacher, wind: float,
          tilt: float, tmp: Path, drone: str = "sphere",
          cell_done: Callable[[dict], None] | None = None) -> list[dict]:
    """One row per cell (size, then spacing): its corridors, the layouts validation refused
    (``skipped``), the teacher's success ``calm`` and ``disturbed`` (wind ``wind`` m/s^2,
    camera tilt ``tilt``) and every failed flight, the corridors written under ``tmp``, on
    the body ``drone``. ``cell_done(row)`` after each cell."""
    cells = []
    body = {"drone": {"model": drone}}  # named: the default body is not the sphere
    radius = DroneConfig(**body["drone"]).cross_section_radius
    calm = body
    disturbed = {**body, "disturbances": {"wind_accel": wind, "camera_tilt_gain": tilt}}
    for k, (size, spacing) in enumerate((s, sp) for s in sizes for sp in spacings):
        configs = {shape: cell_config(size, spacing, walls, seed + k, shape)
                   for shape in ("cube", "sphere")}
        levels, skipped = [], []
        for i in range(corridors):  # cube and sphere corridors in turn
            try:
                lvl = layout(configs["cube" if i % 2 == 0 else "sphere"], i,
                             name=f"c{k:03d}_{i:03d}", drone_radius=radius)
            except PassnavError as exc:  # a layout validation refuses (the reason is kept)
                skipped.append(str(exc))
                continue
            levels.append(write_level(lvl, tmp / lvl.name, force=True, with_map=False))
        row = {"size": size, "spacing": spacing, "seed": seed + k, "corridors": len(levels),
               "skipped": skipped, "failures": []}
        for name, env in (("calm", calm), ("disturbed", disturbed)):
            flights = check_flyable(levels, starts=1, seed=seed, env_config=env,
                                    teacher=teacher) if levels else []
            row[name] = float(np.mean([f.success for f in flights])) if flights else math.nan
            row["failures"] += [{"condition": name, "level": f.level, "walls": f.walls,
                                 "passages": f.passages, "collision": f.collision}
                                for f in flights if not f.success]
        cells.append(row)
        if cell_done is not None:
            cell_done(row)
    return cells


def plot(cells: list[dict], sizes: Sequence[float], spacings: Sequence[float],
         bar: float = 0.99) -> bytes:
    """Success per cell, calm beside disturbed, the ``bar`` contour in white; PNG bytes."""
    import matplotlib.pyplot as plt

    sizes, spacings = list(sizes), list(spacings)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), layout="constrained")
    for ax, cond in zip(axes, ("calm", "disturbed")):
        grid = np.full((len(sizes), len(spacings)), np.nan)
        for c in cells:
            grid[sizes.index(c["size"]), spacings.index(c["spacing"])] = c[cond]
        im = ax.imshow(grid, origin="lower", aspect="auto", vmin=0.5, vmax=1.0, cmap="viridis")
        if min(grid.shape) >= 2:  # a contour needs a 2 x 2 grid
            ax.contour(grid, levels=[bar], colors="white", linewidths=2)
        for i in range(len(sizes)):
            for j in range(len(spacings)):
                ax.text(j, i, f"{grid[i, j]:.2f}", ha="center", va="center", fontsize=7,
                        color="black" if grid[i, j] > 0.8 else "white")
        ax.set_xticks(range(len(spacings)), [f"{s:g}" for s in spacings])
        ax.set_yticks(range(len(sizes)), [f"{s:g}" for s in sizes])
        ax.set(xlabel="wall spacing, centre to centre (m)", ylabel="passage opening (m)",
               title=f"scripted teacher, {cond} (white: success {bar})")
        fig.colorbar(im, ax=ax, label="success")
    return figure_png(fig)
