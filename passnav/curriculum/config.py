"""Curriculum configuration: the ladder's stages, PLR's settings, and ``TrainConfig.curriculum``.

The default ladder is package data (``passnav/data/curriculum/ladder.yaml``), read with
:mod:`importlib.resources`, so an installed wheel finds it anywhere.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, model_validator

from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel, load_yaml_model
from passnav.levels.generator import GeneratorConfig

CurriculumKind = Literal["none", "ladder", "plr", "random"]


def default_ladder_path() -> Path:
    """The shipped ladder file (a LadderConfig), inside the installed package."""
    return Path(str(resources.files("passnav") / "data" / "curriculum" / "ladder.yaml"))


def whole_space_path() -> Path:
    """The shipped generator config of the whole space (package data)."""
    return Path(str(resources.files("passnav") / "data" / "curriculum" / "whole_space.yaml"))


def whole_space() -> GeneratorConfig:
    """The generator's whole space: 3-8 walls 3-5 m apart, 1.6-2.4 m cube and sphere
    passages, random shade order (``passnav/data/curriculum/whole_space.yaml``)."""
    return load_yaml_model(GeneratorConfig, whole_space_path())


def wide_space_path() -> Path:
    """The shipped generator config of the wide space (package data)."""
    return Path(str(resources.files("passnav") / "data" / "curriculum" / "wide_space.yaml"))


def wide_space() -> GeneratorConfig:
    """The wide space: the corridors the scripted teacher flies >= 0.99 of the time, calm and
    disturbed (``passnav/data/curriculum/wide_space.yaml``; docs/levels.md, "The wide
    space")."""
    return load_yaml_model(GeneratorConfig, wide_space_path())


class Stage(StrictModel):
    """One rung of the ladder: generator overrides plus domain randomisation."""

    name: str
    generator: GeneratorConfig = Field(default_factory=GeneratorConfig,
                                       description="The stage's level distribution; its seed is "
                                       "replaced by the ladder's.")
    noise: float = Field(0.0, ge=0, le=1, description="Image-noise strength.")
    wind: float = Field(0.0, ge=0, description="Wind gust acceleration, m/s^2.")


class LadderConfig(StrictModel):
    """Stages and the promotion rule."""

    stages: list[Stage] = Field(min_length=1)
    window: int = Field(30, ge=1, description="Episodes in the rolling success window.")
    promote_above: float = Field(0.7, ge=0, le=1, description="Promote at success >= this.")
    demote_below: float = Field(0.3, ge=0, le=1, description="Demote at success < this.")
    seed: int = Field(0, ge=0, description="Base seed of generated levels.")

    @model_validator(mode="after")
    def _bounds(self) -> LadderConfig:
        if self.demote_below > self.promote_above:
            raise ValueError("demote_below must not exceed promote_above")
        for i, st in enumerate(self.stages):
            if not st.name:
                raise ValueError(f"stages.{i}.name is empty")
        return self


class PLRConfig(StrictModel):
    """Prioritized Level Replay settings."""

    buffer_size: int = Field(64, ge=1, description="Levels kept for replay.")
    replay_probability: float = Field(0.5, ge=0, le=1,
                                      description="Chance to replay (else a new level).")
    temperature: float = Field(0.1, gt=0, description="β of the rank prioritisation.")
    staleness_coef: float = Field(0.1, ge=0, le=1, description="ρ, the staleness mix.")
    score: Literal["abs_gae", "positive_gae"] = Field("abs_gae")
    seed: int = Field(0, ge=0, description="Seed of the scheduler's RNG and levels.")
    generator: GeneratorConfig = Field(default_factory=lambda: GeneratorConfig(shape="mixed"),
                                       description="Distribution of new levels; its seed is "
                                       "replaced by the scheduler's.")


class CurriculumSettings(StrictModel):
    """``TrainConfig.curriculum``: where training levels come from.

    ``kind`` none trains on ``TrainConfig.levels``; otherwise those levels are only the
    evaluation set, and the scheduler's levels are generated with generator seed
    ``(its seed) + run.seed``, so two training seeds see different corridors.
    """

    kind: CurriculumKind = Field("none", description="none | ladder | plr | random.")
    ladder: LadderConfig | None = Field(None, description="Stages and thresholds (kind ladder).")
    plr: PLRConfig | None = Field(None, description="Replay settings (kind plr).")
    random: GeneratorConfig | None = Field(None, description="Level distribution (kind random).")
    cache_size: int = Field(256, ge=4, description="Level directories kept in level_cache/.")

    @model_validator(mode="after")
    def _defaults(self) -> CurriculumSettings:
        if self.kind == "ladder" and self.ladder is None:
            self.ladder = load_yaml_model(LadderConfig, default_ladder_path())
        if self.kind == "plr" and self.plr is None:
            self.plr = PLRConfig()
        if self.kind == "random" and self.random is None:
            self.random = GeneratorConfig(shape="mixed")
        return self


def load_curriculum_file(kind: CurriculumKind, path: str | Path) -> dict[str, Any]:
    """The ``curriculum`` section for ``kind`` from a YAML file (validated, one-line errors).

    The file holds a LadderConfig (ladder), a PLRConfig (plr) or a GeneratorConfig (random).
    """
    models = {"ladder": LadderConfig, "plr": PLRConfig, "random": GeneratorConfig}
    if kind not in models:
        raise PassnavError(f"--curriculum-config needs --curriculum ladder|plr|random, got {kind!r}")
    model = load_yaml_model(models[kind], path)
    return {"kind": kind, kind: model.model_dump(mode="json")}
