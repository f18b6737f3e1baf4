"""Procedural corridor layouts: :class:`GeneratorConfig` and :func:`layout`, from seeds.

:func:`layout` is a pure function from a :class:`GeneratorConfig` (and an index in a set) to a
:class:`~passnav.levels.model.Level`; :mod:`passnav.levels.writers` turns it into files
(meshes, URDF, map) atomically. The same seed and config give byte-identical files.

Default layout (documented choice, see ``docs/levels.md``): 5 walls 4 m apart, first wall 3.6 m
ahead of the start, exit line 0.4 m past the last wall, so a successful episode at the env's
0.4 m/s forward speed and 0.5 s actions takes about 98 actions, as in the paper. Passages are
2 m cubes (the learnable geometry of DESIGN.md's second probe); each passage centre lies within
±1.5 m laterally and ±0.8 m vertically of the corridor axis, and within ±1.2 m / ±0.8 m of the
previous passage, which keeps the shift between walls reachable.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel
from passnav.levels.model import (
    Appearance,
    Corridor,
    Level,
    Passage,
    StartRegion,
    Wall,
)

Range = tuple[float, float]


class GeneratorConfig(StrictModel):
    """Everything that shapes a generated corridor. Ranges are ``(lo, hi)``, drawn uniformly."""

    shape: Literal["cube", "sphere", "mixed"] = Field(
        "cube", description="Passage shape; mixed draws cube or sphere per wall."
    )
    walls: int = Field(5, ge=1, le=50, description="Number of walls (passages).")
    first_wall: float = Field(3.6, gt=0, description="Distance from the start to wall 1, m.")
    spacing: Range = Field((4.0, 4.0), description="Centre-to-centre wall distance, m.")
    exit_gap: float = Field(0.4, gt=0, description="Exit line distance past the last wall, m.")
    passage_size: Range = Field((2.0, 2.0), description="Passage edge / diameter, m.")
    lateral_offset: Range = Field(
        (-1.5, 1.5), description="Passage centre y relative to the corridor axis, m."
    )
    vertical_offset: Range = Field(
        (-0.8, 0.8), description="Passage centre z relative to mid-height, m."
    )
    max_lateral_shift: float | None = Field(
        1.2, gt=0, description="Max |Δy| between consecutive passages, m; None: unbounded."
    )
    max_vertical_shift: float | None = Field(
        0.8, gt=0, description="Max |Δz| between consecutive passages, m; None: unbounded."
    )
    wall_thickness: float = Field(0.3, gt=0, description="Wall slab thickness, m.")
    corridor_width: float = Field(6.0, gt=0, description="Corridor width, m.")
    corridor_height: float = Field(4.0, gt=0, description="Corridor height, m.")
    start_y: Range = Field((-0.5, 0.5), description="Start region, lateral, m.")
    start_z: Range = Field((1.5, 2.5), description="Start region, height, m.")
    randomize_appearance: bool = Field(
        True, description="Draw wall shades and texture seeds; False: fixed alternating shades."
    )
    textures: bool = Field(True, description="Give walls a procedural stripe texture.")
    sphere_subdivisions: int = Field(2, ge=1, le=4, description="Icosphere detail of round holes.")
    seed: int = Field(0, ge=0, lt=2**32, description="Seed of the layout and appearance (< 2^32).")

    @model_validator(mode="after")
    def _ranges_ordered(self) -> GeneratorConfig:
        for name in ("spacing", "passage_size", "lateral_offset", "vertical_offset", "start_y",
                     "start_z"):
            lo, hi = getattr(self, name)
            if lo > hi:
                raise ValueError(f"{name}: range ({lo:g}, {hi:g}) has lo > hi")
        if self.spacing[0] <= 0 or self.passage_size[0] <= 0:
            raise ValueError("spacing and passage_size must be positive")
        return self


#: Two shade bands; consecutive walls alternate so a passage always reads against the wall
#: behind it in grayscale (TinyRenderer shades parallel faces identically).
DARK_BAND = (0.12, 0.32)
LIGHT_BAND = (0.62, 0.85)


def _round(x: float) -> float:
    return float(round(float(x), 4))


def _draw_centre(rng: np.random.Generator, lo: float, hi: float, prev: float | None,
                 shift: float | None) -> float:
    if prev is not None and shift is not None:
        lo, hi = max(lo, prev - shift), min(hi, prev + shift)
    return float(rng.uniform(lo, hi)) if hi > lo else lo


#: The tag that puts a training level in its own seed stream (see :func:`layout`).
TRAINING_STREAM = 0x74726E67  # "trng"


def layout(cfg: GeneratorConfig, index: int = 0, name: str | None = None, *,
           training: bool = False) -> Level:
    """Draw one level's layout (no files).

    Level ``index`` of a set uses ``numpy.random.default_rng([seed, index])``: every set that
    ``passnav generate`` writes (all shipped and documented evaluation sets). With
    ``training=True`` (the levels a curriculum generates) it uses
    ``[seed, index, TRAINING_STREAM]`` instead. numpy's SeedSequence pads its entropy with
    zeros, so ``[seed, index]`` is ``[seed, index, 0]``: a training level and an evaluation
    level never share a random state, whatever the seeds, and no training run can regenerate
    an evaluation set.

    Passages that would not fit are clamped into the wall, so any valid config gives a valid
    level or a clear :class:`PassnavError` (e.g. a passage larger than the corridor).
    """
    entropy = [cfg.seed, index, TRAINING_STREAM] if training else [cfg.seed, index]
    rng = np.random.default_rng(entropy)
    mid = cfg.corridor_height / 2
    walls: list[Wall] = []
    x = cfg.first_wall
    prev_y = prev_z = None
    for i in range(cfg.walls):
        if i > 0:
            x += float(rng.uniform(*cfg.spacing))
        size = float(rng.uniform(*cfg.passage_size))
        half = size / 2
        y_lim = cfg.corridor_width / 2 - 0.2 - half
        z_lo, z_hi = 0.2 + half, cfg.corridor_height - 0.2 - half
        if y_lim < 0 or z_hi < z_lo:
            raise PassnavError(
                f"passage_size: a {size:.2f} m passage does not fit a {cfg.corridor_width:g} x "
                f"{cfg.corridor_height:g} m corridor with 0.2 m of wall around it"
            )
        y_lo, y_hi = max(cfg.lateral_offset[0], -y_lim), min(cfg.lateral_offset[1], y_lim)
        zl, zh = max(mid + cfg.vertical_offset[0], z_lo), min(mid + cfg.vertical_offset[1], z_hi)
        y_hi, zh = max(y_hi, y_lo), max(zh, zl)
        y = _draw_centre(rng, y_lo, y_hi, prev_y, cfg.max_lateral_shift)
        z = _draw_centre(rng, zl, zh, prev_z, cfg.max_vertical_shift)
        prev_y, prev_z = y, z
        shape = cfg.shape if cfg.shape != "mixed" else ("cube", "sphere")[int(rng.integers(2))]
        if cfg.randomize_appearance:
            band = DARK_BAND if i % 2 == 0 else LIGHT_BAND
            shade = float(rng.uniform(*band))
        else:
            shade = (DARK_BAND if i % 2 == 0 else LIGHT_BAND)[0] + 0.05
        tex = int(rng.integers(0, 2**31 - 1)) if cfg.textures else None
        walls.append(
            Wall(
                x=_round(x),
                thickness=_round(cfg.wall_thickness),
                appearance=Appearance(shade=_round(shade), texture_seed=tex),
                passage=Passage(shape=shape, y=_round(y), z=_round(z), size=_round(size)),
                mesh=f"meshes/wall_{i:02d}.obj",
            )
        )
    exit_x = x + cfg.wall_thickness / 2 + cfg.exit_gap
    try:
        return Level(
            name=name or f"level_{index:03d}",
            seed=cfg.seed,
            corridor=Corridor(
                length=_round(exit_x + 2.0), width=_round(cfg.corridor_width),
                height=_round(cfg.corridor_height),
            ),
            start=StartRegion(x=0.0, y=cfg.start_y, z=cfg.start_z),
            exit_x=_round(exit_x),
            walls=walls,
        )
    except ValueError as exc:  # pydantic ValidationError is a ValueError
        msg = str(exc).splitlines()
        raise PassnavError(f"generator config (seed {cfg.seed}): {msg[-1].strip()}") from None
