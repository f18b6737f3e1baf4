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

from typing import Any, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel
from passnav.levels.model import (
    DRONE_RADIUS,
    Appearance,
    Corridor,
    Level,
    Passage,
    StartRegion,
    Wall,
)

Range = tuple[float, float]

#: The default shade bands: consecutive walls alternate between them so a passage always reads
#: against the wall behind it in grayscale (TinyRenderer shades parallel faces identically).
DARK_BAND = (0.12, 0.32)
LIGHT_BAND = (0.62, 0.85)


class GeneratorConfig(StrictModel):
    """Everything that shapes a generated corridor. Ranges are ``(lo, hi)``, drawn uniformly."""

    shape: Literal["cube", "sphere", "mixed"] = Field(
        "cube", description="Passage shape; mixed draws cube or sphere per wall."
    )
    walls: int | tuple[int, int] = Field(
        5, description="Walls (passages) per level: a number, or a range (lo, hi) drawn per level "
        "(both ends included), 1..50.")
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
    first_shade: Literal["dark", "light", "random"] = Field(
        "dark", description="Shade band of the first wall; the walls after it alternate bands, so "
        "a passage always reads against the wall behind it. random: drawn per level.")
    dark_band: Range = Field((0.12, 0.32), description="Gray range of dark walls, 0..1.")
    light_band: Range = Field((0.62, 0.85), description="Gray range of light walls, 0..1.")
    corridor_shade: Range = Field((0.55, 0.55), description="Gray range of the corridor shell "
                                  "(floor, ceiling, side walls), drawn per level, 0..1.")
    sphere_subdivisions: int = Field(2, ge=1, le=4, description="Icosphere detail of round holes.")
    seed: int = Field(0, ge=0, lt=2**32, description="Seed of the layout and appearance (< 2^32).")

    @field_validator("walls", mode="before")
    @classmethod
    def _walls_text(cls, value: Any) -> Any:
        """``"5"`` or ``"3-8"`` (the command line's form) -> 5 or (3, 8)."""
        if isinstance(value, str):
            lo, sep, hi = value.strip().partition("-")
            try:
                return (int(lo), int(hi)) if sep else int(lo)
            except ValueError:
                raise ValueError("expected a number N or a range LO-HI") from None
        return value

    @model_validator(mode="after")
    def _ranges_ordered(self) -> GeneratorConfig:
        for name in ("spacing", "passage_size", "lateral_offset", "vertical_offset", "start_y",
                     "start_z", "dark_band", "light_band", "corridor_shade"):
            lo, hi = getattr(self, name)
            if lo > hi:
                raise ValueError(f"{name}: range ({lo:g}, {hi:g}) has lo > hi")
        lo, hi = self.wall_range
        if not 1 <= lo <= hi <= 50:
            raise ValueError(f"walls: {self.walls} must be a number or a range (lo <= hi) within 1..50")
        for name in ("dark_band", "light_band", "corridor_shade"):
            if not 0 <= getattr(self, name)[0] <= getattr(self, name)[1] <= 1:
                raise ValueError(f"{name}: {getattr(self, name)} must lie within [0, 1]")
        if self.light_band[0] - self.dark_band[1] < MIN_BAND_GAP:
            raise ValueError(f"light_band starts {self.light_band[0]:g}, dark_band ends "
                             f"{self.dark_band[1]:g}: keep them at least {MIN_BAND_GAP:g} apart so "
                             "a passage reads against the wall behind it")
        if self.spacing[0] <= 0 or self.passage_size[0] <= 0:
            raise ValueError("spacing and passage_size must be positive")
        return self

    @property
    def wall_range(self) -> tuple[int, int]:
        """``walls`` as a range (lo, hi); a number n gives (n, n)."""
        return (self.walls, self.walls) if isinstance(self.walls, int) else tuple(self.walls)


#: The least gap between the dark band's top and the light band's bottom (gray levels).
MIN_BAND_GAP = 0.2


def _round(x: float) -> float:
    return float(round(float(x), 4))


def _draw_centre(rng: np.random.Generator, lo: float, hi: float, prev: float | None,
                 shift: float | None) -> float:
    if prev is not None and shift is not None:
        lo, hi = max(lo, prev - shift), min(hi, prev + shift)
    return float(rng.uniform(lo, hi)) if hi > lo else lo


#: The tag that puts a training level in its own seed stream (see :func:`layout`).
TRAINING_STREAM = 0x74726E67  # "trng"
#: The tag of the second random stream of a level: its wall count, first shade band and
#: corridor shade. Drawing them apart leaves the layouts of configs without these options
#: byte for byte as they were.
EXTRAS_STREAM = 0x78747261  # "xtra"


def layout(cfg: GeneratorConfig, index: int = 0, name: str | None = None, *,
           drone_radius: float = DRONE_RADIUS,
           training: bool = False) -> Level:
    """Draw one level's layout (no files). ``drone_radius`` above the sphere's (a
    quadrotor's cross-section radius) also checks that the body fits every passage.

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
    extras = np.random.default_rng([*entropy, EXTRAS_STREAM])
    lo, hi = cfg.wall_range
    n_walls = int(extras.integers(lo, hi + 1)) if hi > lo else lo
    if cfg.first_shade == "random":
        flip = int(extras.integers(2))
    else:
        flip = int(cfg.first_shade == "light")
    bands = (cfg.dark_band, cfg.light_band)
    c_lo, c_hi = cfg.corridor_shade
    corridor_shade = float(extras.uniform(c_lo, c_hi)) if c_hi > c_lo else c_lo
    mid = cfg.corridor_height / 2
    walls: list[Wall] = []
    x = cfg.first_wall
    prev_y = prev_z = None
    for i in range(n_walls):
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
        band = bands[(i + flip) % 2]
        shade = float(rng.uniform(*band)) if cfg.randomize_appearance else band[0] + 0.05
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
        level = Level(
            name=name or f"level_{index:03d}",
            seed=cfg.seed,
            corridor=Corridor(
                length=_round(exit_x + 2.0), width=_round(cfg.corridor_width),
                height=_round(cfg.corridor_height), shade=_round(corridor_shade),
            ),
            start=StartRegion(x=0.0, y=cfg.start_y, z=cfg.start_z),
            exit_x=_round(exit_x),
            walls=walls,
        )
    except ValueError as exc:  # pydantic ValidationError is a ValueError
        errors = getattr(exc, "errors", None)
        msg = (errors()[0]["msg"].removeprefix("Value error, ") if callable(errors)
               else str(exc).splitlines()[-1].strip())
        raise PassnavError(f"generator config (seed {cfg.seed}), level {index}: {msg}") from None
    if drone_radius != DRONE_RADIUS:  # a larger body (the quadrotor's arms): does it fit?
        problems = level.geometry_problems(drone_radius)
        if problems:
            raise PassnavError(f"generator config (seed {cfg.seed}), level {index}: "
                               f"{problems[0]}")
    return level
