"""A sweep's runs: every (row, grid point, seed) of a :class:`~passnav.studies.schema.SweepConfig`
as one picklable :class:`RunSpec` (its run directory ``OUT/runs/NAME``, its preset, run YAML
and dotted overrides, its evaluations), in a fixed order (:func:`expand`)."""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.studies.schema import SweepConfig, SweepRow


@dataclass
class RunSpec:
    """One run of a sweep (picklable; sent to a worker process or a Ray task)."""

    name: str
    row: str
    seed: int
    out: str
    preset: str
    config: str | None
    overrides: dict[str, Any]
    eval: dict[str, Any]
    continues: str | None = None  # a run directory to copy and resume (SweepRow.continues)
    policy: tuple[str, ...] | None = None  # policy files to evaluate, no training: an
    # ensemble when several (SweepRow.policy)
    teacher: dict[str, Any] | None = None  # the teacher's settings to evaluate it with


def _policies(policy: str | list[str] | None, seed: int) -> tuple[str, ...] | None:
    if policy is None:
        return None
    return tuple(p.format(seed=seed) for p in ([policy] if isinstance(policy, str) else policy))


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9.=-]+", "_", text).strip("_") or "run"


def expand(cfg: SweepConfig, out: str | Path) -> list[RunSpec]:
    """The runs of a sweep, in a fixed order: rows x grid product x seeds."""
    from passnav.training.config import canonical_key

    rows = cfg.rows or [SweepRow(name="base")]
    keys = list(cfg.grid)
    combos = list(itertools.product(*(cfg.grid[k] for k in keys))) if keys else [()]
    specs = []
    for row, combo in itertools.product(rows, combos):
        grid_over = dict(zip(keys, combo, strict=True))
        label = ",".join([*([row.name] if cfg.rows else []),
                          *(f"{k.split('.')[-1]}={v}" for k, v in grid_over.items())]) or "base"
        for seed in cfg.seeds:
            given = {**cfg.base, **row.overrides, **grid_over}
            overrides = {canonical_key(k): v for k, v in given.items()}
            overrides["run.seed"] = seed
            if cfg.steps is not None:
                overrides["run.total_timesteps"] = cfg.steps
            overrides.setdefault("run.torch_threads", 1)
            name = cfg.run_name.format(row=_slug(label), seed=seed)
            specs.append(RunSpec(name, label, seed, str(Path(out) / "runs" / name),
                                 row.preset or cfg.preset, row.config or cfg.config,
                                 overrides, cfg.eval.model_dump(),
                                 row.continues.format(seed=seed) if row.continues else None,
                                 _policies(row.policy, seed), row.teacher))
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise PassnavError("sweep: two runs get the same directory name; rename the rows")
    return specs
