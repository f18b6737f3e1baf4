"""A run's results, typed (:class:`RunRecord`): what the studies read of a run folder, and
how evaluation files are read and joined (:func:`read_results`, :func:`join`).

A run folder holds each evaluation NAME (a study's condition, or a ``passnav eval --out
RUN/eval_NAME``) as ``eval_NAME.json``, ``{"meta": {...}, "results": [...]}``, one result per
level set: ``passnav eval``'s summary (``levels``, ``sets``, ``success`` ``{"mean", "std"}``,
``per_set`` ``[{"success", ...}]`` with ``episodes_per_set``, ``per_level`` ``{corridor:
{"episodes", "success", "failed_after_passages"}}``, and the :data:`METRICS`). That is the one
layout read; run folders of the layouts before it were converted once by
``scripts/convert_run_folders.py``.

Layer: ``storage`` (it imports ``core`` and :mod:`passnav.storage.run_folder`).
"""

from __future__ import annotations

import csv
import itertools
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from passnav.storage.run_folder import RecordedConfig, RunFolder

#: The figures of a result besides success (each ``{"mean": x}`` or a number).
METRICS = ("collision", "timeout", "length", "reward")


def name_seed(folder: str) -> tuple[str, int | None]:
    """``(NAME, SEED)`` of a run folder named ``NAME_sSEED`` or ``sSEED``; else ``(folder,
    None)``."""
    m = re.fullmatch(r"(.*?)_?s(\d+)", folder)
    return (m.group(1), int(m.group(2))) if m else (folder, None)


def same_levels(flown: str, named: str) -> bool:
    """Whether a result's level set ``flown`` is the ``named`` one; a study's own set
    ``{sweep}/levels/NAME`` is flown as ``SWEEP_OUT/levels/NAME``, a run's own
    ``{run}/levels/NAME`` (e.g. a DAgger run's training corridors) as ``RUN/levels/NAME``."""
    for placeholder in ("{sweep}", "{run}"):
        if named.startswith(placeholder + "/"):
            return flown.endswith(named.removeprefix(placeholder))
    return flown == named


def read_results(path: Path) -> list[dict]:
    """The results of an evaluation file: an ``eval_NAME.json`` (or ``passnav noise-test``'s
    ``robustness.json``: a result per noise level) as they are; a sweep's ``result.json`` as
    one result per level set of its ``eval.levels`` (mean, and std over sets, only)."""
    data = json.loads(path.read_text())
    if "results" in data:
        return data["results"]
    keys = {"collision": "collision_rate", "timeout": "timeout_rate", "length": "length",
            "reward": "reward"}  # a METRICS figure -> its result.json key
    return [{"levels": key, "sets": ev.get("sets", 1),
             "success": {"mean": ev["success_rate"],
                         "std": ev.get("success_std_over_sets", math.nan)},
             **{m: {"mean": ev[k]} for m, k in keys.items() if k in ev}}
            for key, ev in data.get("eval", {}).items()
            if ":" not in key]  # CONDITION:LEVELS: a condition's, in its eval_CONDITION.json


@dataclass(frozen=True)
class Figures:
    """A test's figures from one or more results: ``success`` (mean over the episodes),
    ``std`` (over sets; NaN where the blocks joined differ in size), ``sets``, ``levels``,
    ``per_level`` (None when unknown) and ``metrics`` (those of :data:`METRICS` known)."""

    success: float
    std: float
    sets: int
    levels: str
    per_level: dict[str, dict] | None
    metrics: dict[str, float] = field(default_factory=dict)


def _value(result: dict, key: str) -> float | None:
    v = result.get(key)
    return v["mean"] if isinstance(v, dict) else v


def _chunks(result: dict) -> list[dict] | None:
    """A result's blocks of episodes in order: its sets (``passnav eval``), or the whole
    result as one block (an ensemble's file: one success over N episodes); None when only
    the mean is known (a result.json)."""
    if "per_set" in result:
        return [{"episodes": result["episodes_per_set"], **s} for s in result["per_set"]]
    if isinstance(result.get("success"), (int, float)):
        return [{"episodes": result["episodes"],
                 **{k: result[k] for k in ("success", *METRICS) if k in result}}]
    return None


def merge_per_level(parts: list[dict]) -> dict:
    """Per-corridor figures of several evaluations of the same corridors, as one."""
    out: dict[str, dict] = {}
    for part in parts:
        for name, lv in part.items():
            o = out.setdefault(name, {"episodes": 0, "wins": 0.0, "failed_after_passages": {}})
            o["episodes"] += lv["episodes"]
            o["wins"] += lv["success"] * lv["episodes"]
            for k, n in lv.get("failed_after_passages", {}).items():
                o["failed_after_passages"][k] = o["failed_after_passages"].get(k, 0) + n
    return {name: {"episodes": o["episodes"], "success": o["wins"] / o["episodes"],
                   "failed_after_passages": o["failed_after_passages"]}
            for name, o in sorted(out.items())}


def join(found: list[dict], levels: str, episodes: int | None = None) -> Figures | None:
    """The figures of ``found`` (results of one level set ``levels``, in order): one result
    as it is; several joined block by block; with ``episodes``, the first N episodes (None
    when the results hold fewer, or N is not on a block's end, or a result is a mean
    alone)."""
    if not found:
        return None
    if len(found) == 1 and episodes is None:  # a result as it is (the committed tables)
        r = found[0]
        std = r["success"]["std"] if isinstance(r["success"], dict) else 0.0  # one block
        return Figures(_value(r, "success"), std, r.get("sets", 1), r["levels"],
                       r.get("per_level"),
                       {m: _value(r, m) for m in METRICS if _value(r, m) is not None})
    want = episodes or math.inf
    blocks: list[dict] = []
    whole: list[dict | None] = []  # the per-corridor figures of each result taken whole
    taken = 0
    for r in found:
        if taken >= want:
            break
        chunks = _chunks(r)
        if chunks is None:
            return None  # a mean alone does not join nor split
        take = []
        for c in chunks:
            if taken >= want:
                break
            take.append(c)
            taken += c["episodes"]
        blocks += take
        whole.append(r.get("per_level") if len(take) == len(chunks) else None)
    if episodes is not None and taken != episodes:
        return None  # fewer episodes than asked, or not on a block's end
    same = len({c["episodes"] for c in blocks}) == 1  # alike sets: their std, as evaluate's
    return Figures(sum(c["success"] * c["episodes"] for c in blocks) / taken,
                   float(np.std([c["success"] for c in blocks])) if same else math.nan,
                   len(blocks), levels,
                   merge_per_level(whole) if whole and all(whole) else None,
                   {m: sum(c[m] * c["episodes"] for c in blocks) / taken
                    for m in METRICS if all(m in c for c in blocks)})


@dataclass(frozen=True)
class RunRecord:
    """A run's results as recorded in its folder ``root``.

    ``name``, ``seed``: from the folder's name (``NAME_sSEED``), unless given;
    ``config``: its ``config.yaml`` (None without one); ``evaluations``: per evaluation NAME
    the results of ``eval_NAME.json``; ``metrics``: the rows of ``metrics.csv`` as written
    (strings; empty without one); ``train_time``: ``train_time.json`` (empty without one);
    ``result``: a sweep's ``result.json`` (None without one).
    """

    root: Path
    name: str
    seed: int | None
    config: RecordedConfig | None
    evaluations: dict[str, list[dict]]
    metrics: list[dict[str, str]]
    train_time: dict[str, Any]
    result: dict[str, Any] | None

    @classmethod
    def read(cls, root: str | Path, name: str | None = None, seed: int | None = None
             ) -> RunRecord:
        folder = RunFolder(root)
        own_name, own_seed = name_seed(folder.root.name)
        metrics: list[dict[str, str]] = []
        if folder.metrics.is_file():
            with folder.metrics.open(newline="") as f:
                metrics = list(csv.DictReader(f))
        return cls(folder.root, own_name if name is None else name,
                   own_seed if seed is None else seed,
                   folder.recorded_config() if folder.config.is_file() else None,
                   {n: read_results(p) for n, p in folder.eval_files().items()},
                   metrics, folder.read_train_time(), folder.read_result())

    @classmethod
    def read_all(cls, data: Path, names: set[str] | None = None) -> list[RunRecord]:
        """The record of each run folder of ``data`` (``NAME_sSEED`` or ``sSEED``), in name
        order; ``names``: only these folders (a study's own runs in a shared directory)."""
        runs = sorted(p for p in Path(data).glob("*s[0-9]*") if p.is_dir()
                      and (names is None or p.name in names))
        return [cls.read(run) for run in runs if name_seed(run.name)[1] is not None]

    def figures(self, name: str, levels: str, files: list[str] | None = None,
                noise: float | None = None, episodes: int | None = None) -> Figures | None:
        """Evaluation ``name`` on ``levels``, or the results on ``levels`` (at ``noise``) of
        ``files`` of the folder joined in order (None when one is missing); then the first
        ``episodes`` episodes (:func:`join`)."""
        if files is None:
            one = self.evaluation(name, levels)
            return join([] if one is None else [one], levels, episodes)
        found = []
        for f in files:
            if not (self.root / f).is_file():
                return None
            found += [r for r in read_results(self.root / f)
                      if same_levels(r.get("levels", ""), levels)
                      and (r.get("noise") or 0.0) == (noise or 0.0)]
        return join(found, levels, episodes)

    def cost_minutes(self) -> tuple[float, float] | None:
        """``(CPU, wall)`` minutes of its training (``train_time.json``; CPU: user +
        system), to 0.1; None without a record."""
        t = self.train_time
        if not t:
            return None
        return (round((t["train_cpu_s"] + t["train_sys_s"]) / 60, 1),
                round(t["train_wall_s"] / 60, 1))

    def phase_minutes(self) -> float:
        """The minutes its metrics log for the training phases (rollout, optimize, collect,
        fit: the periodic evaluations left out); 0 for a run that logs none (SB3's)."""
        phases = [k for k in ("rollout_s", "optimize_s", "collect_s", "fit_s")
                  if self.metrics and k in self.metrics[0]]
        return sum(float(m[k] or 0) for m in self.metrics for k in phases) / 60

    def throughput_minutes(self) -> list[float] | None:
        """Per metrics row: the training minutes so far by its logged throughput (the sum of
        the steps between rows / ``steps_per_s``, so the periodic evaluations are left out);
        None for a run that logs no throughput."""
        if not self.metrics or "steps_per_s" not in self.metrics[0]:
            return None
        steps = [float(m["global_step"]) for m in self.metrics]
        return list(itertools.accumulate(
            (b - a) / float(m["steps_per_s"]) / 60
            for a, b, m in zip([0.0, *steps], steps, self.metrics, strict=False)))

    def evaluation(self, name: str, levels: str) -> dict | None:
        """The result of evaluation ``name`` on ``levels``, or None."""
        return next((r for r in self.evaluations.get(name, [])
                     if same_levels(r.get("levels", ""), levels)), None)

    @property
    def steps_at(self) -> dict[int, int]:
        """Per update logged: the env steps done after it."""
        return {int(m["update"]): int(float(m["global_step"])) for m in self.metrics}

    def pooled_rollout(self, start: int, end: int, key: str = "success_rate"
                       ) -> tuple[float, int]:
        """(mean, episodes) of ``key`` (success_rate, ep_length_mean, ep_reward_mean) over
        the training rollouts of the metrics rows with ``start < global_step <= end``: each
        row's value weighted by its episodes (NaN, 0: none)."""
        n = total = 0.0
        for m in self.metrics:
            episodes = float(m.get("episodes") or 0)
            if start < float(m["global_step"]) <= end and episodes > 0:
                n += episodes
                total += episodes * float(m[key])
        return (total / n if n else math.nan), int(n)
