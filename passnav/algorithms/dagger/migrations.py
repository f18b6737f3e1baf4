"""The DAgger runner's dated conversions of what an older passnav wrote (the dates and what
each converts: the table of :mod:`passnav.rl.migrations`, which lists every one;
``tests/test_migrations.py`` tests each). :func:`moved_generator` and the shared
:func:`passnav.algorithms.ppo.migrations.from_ppo` are the runner's config migrations
(:attr:`passnav.training.registry.Runner.migrations`); :func:`legacy_dataset` is read by
:func:`passnav.algorithms.dagger.checkpoint.reload_aggregate`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError, notice

# ---------------------------------------------------------------------- 2026-12-15


def moved_generator(data: Any, source: str = "config") -> Any:
    """``dagger.generator`` (configs written before 2026-12-15) is ``curriculum.random`` now,
    with ``curriculum.kind: random``: DAgger draws its corridors from there."""
    if not isinstance(data, dict) or not isinstance(data.get("dagger"), dict) \
            or "generator" not in data["dagger"]:
        return data
    dagger = dict(data["dagger"])
    generator = dagger.pop("generator")
    curriculum = {**(data.get("curriculum") or {}), "kind": "random", "random": generator}
    notice("dagger.generator is now curriculum.random (with curriculum.kind: random)")
    return {**data, "dagger": dagger, "curriculum": curriculum}


# ---------------------------------------------------------------------- 2026-12-17


def legacy_dataset(dataset: Any, path: Path, rounds: int, steps_per_round: int) -> int:
    """Load a DAgger run's single-file aggregate of before 2026-12-17 (``dataset.npz``, the
    samples of its first rounds) into ``dataset`` (an AggregateDataset); the first round
    whose samples are still to be replayed from the per-round files.

    Raises:
        PassnavError: the file's samples are not whole rounds up to ``rounds`` (a kill
            between writing it and ``last.pt``).
    """
    dataset.load(path)
    first, extra = divmod(dataset.seen, steps_per_round)
    if extra or first > rounds:
        raise PassnavError(
            f"{path}: {dataset.seen} samples ever added, but last.pt counts {rounds} round(s) "
            f"of {steps_per_round}: the run was killed between writing the two; start it again")
    return first + 1
