"""Sweeps: many training runs from one config, on this machine or a Ray cluster.

A :class:`SweepConfig` names a base (preset, run YAML, dotted overrides), the runs (a
cartesian ``grid`` of dotted overrides and/or an explicit list of ``rows``), the ``seeds``
and a step budget. Every (row, seed) is one run directory ``OUT/runs/NAME_sSEED``, trained
with :func:`passnav.training.train.train` and then evaluated deterministically with
:func:`passnav.evaluation.evaluate.evaluate` on ``eval.levels``; its summary goes to ``result.json`` in
the run directory and into ``OUT/sweep.json`` / ``OUT/sweep.csv``; ``OUT/seeds.{json,csv,md}``
(:func:`passnav.studies.compare.seed_table`) gives every evaluation per seed, with the mean and the minimum.

* Each run is complete and resumable on its own: a run whose ``result.json`` has the
  requested budget is skipped, one with a checkpoint is resumed (also when the budget grew:
  it continues to the new budget), others start fresh.
* A run that raises is reported and retried once (resuming where it can); a run that fails
  twice is recorded with its error and never stops the others.
* Backends (:func:`passnav.core.jobs.run_jobs`): ``local`` (one process per run, ``workers``
  at a time, default one per core) and ``ray`` (``ray.remote`` tasks of one CPU each;
  ``address`` joins a running cluster, else a local Ray instance is started). Every run uses
  one torch thread and one env, so its numbers do not depend on the backend.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from passnav.core.files import atomic_write_bytes
from passnav.core.jobs import Failed, run_jobs
from passnav.evaluation.conditions import evaluate_plan, evaluate_policy_row
from passnav.levels.shipped import generate_sets
from passnav.storage.run_folder import RunFolder
from passnav.studies.grid import RunSpec, expand
from passnav.studies.schema import SweepConfig


def run_one(spec: RunSpec) -> dict[str, Any]:
    """Train (or resume, or skip) one run, evaluate it, write ``result.json``; in a worker."""
    import torch

    from passnav.evaluation.policies import PolicySpec
    from passnav.training.config import resolve_config
    from passnav.training.curves import read_metrics
    from passnav.training.registry import RUNNERS
    from passnav.training.train import continued_config, train_to_budget

    torch.set_num_threads(1)
    out = Path(spec.out)
    folder = RunFolder(out)
    if spec.policy is not None or spec.teacher is not None:
        return evaluate_policy_row(spec.policy, spec.teacher, spec.eval, out,
                                   {"name": spec.name, "row": spec.row, "seed": spec.seed})
    if spec.continues is not None:
        budget = {k: v for k, v in spec.overrides.items() if k == "run.total_timesteps"}
        cfg = continued_config(Path(spec.continues), out, budget)
    else:
        cfg = resolve_config(spec.preset, spec.config, spec.overrides)
    budget = cfg.run.total_timesteps
    done = folder.read_result()
    if done is not None and done.get("budget") == budget:
        return done
    train_to_budget(cfg, out)
    rows = read_metrics(folder.metrics)
    last = rows[-1] if rows else {}
    final = folder.final_policy(RUNNERS[cfg.algo].checkpoint.suffix)
    result = {
        "name": spec.name, "row": spec.row, "seed": spec.seed, "status": "ok",
        "algo": cfg.algo, "frame_stack": cfg.env.frame_stack,
        "obs_mode": cfg.env.obs_mode, "steps": int(last.get("global_step", 0)),
        "final_policy_loss": last.get("policy_loss"), "final_value_loss": last.get("value_loss"),
        "final_rollout_success": last.get("success_rate"),
        "budget": budget, "eval": evaluate_plan(PolicySpec(str(final)), spec.eval, out),
        "out": str(out),
        **folder.read_train_time(),
    }
    folder.write_result(result)
    return result


CSV_COLUMNS = ("name", "row", "seed", "status", "algo", "frame_stack", "obs_mode", "steps",
               "levels", "success_rate", "collision_rate", "reward", "length",
               "final_rollout_success", "final_policy_loss", "final_value_loss", "attempts",
               "error")


def run_sweep(cfg: SweepConfig, out: str | Path,
              on_result: Callable[[dict[str, Any]], None] | None = None) -> list[dict[str, Any]]:
    """Run every run of ``cfg`` on its backend; returns the results in run order.

    Writes ``OUT/sweep.json`` and ``OUT/sweep.csv`` (one row per run and level set) after
    every finished run, atomically, so an interrupted sweep leaves a readable summary.
    """
    out = Path(out)
    specs = expand(cfg, out)
    out.mkdir(parents=True, exist_ok=True)
    generate_sets({name: spec.args for name, spec in cfg.level_sets.items()}, out / "levels")
    results: dict[str, dict[str, Any]] = {}
    attempts: dict[str, int] = {}

    def done(spec: RunSpec, result: dict[str, Any] | Failed) -> bool:
        if isinstance(result, Failed):
            result = {"name": spec.name, "row": spec.row, "seed": spec.seed,
                      "status": "failed", "error": result.error,
                      "traceback": result.traceback[-4000:]}
        attempts[spec.name] = attempts.get(spec.name, 0) + 1
        result["attempts"] = attempts[spec.name]
        if result["status"] != "ok" and attempts[spec.name] <= cfg.retries:
            return True
        results[spec.name] = result
        _write_summary(out, [results[s.name] for s in specs if s.name in results])
        if cfg.publish is not None and result["status"] == "ok":
            publish_run(Path(spec.out), out if cfg.publish_summary else None, Path(cfg.publish))
        if on_result is not None:
            on_result(result)
        return False

    run_jobs(run_one, specs, done, cfg.workers or os.cpu_count() or 1, cfg.backend, cfg.address)
    ordered = [results[s.name] for s in specs]
    _write_summary(out, ordered)
    return ordered


def _write_summary(out: Path, results: list[dict[str, Any]]) -> None:
    atomic_write_bytes(out / "sweep.json", json.dumps(results, indent=1).encode())
    buf = io.StringIO()
    w = csv.DictWriter(buf, CSV_COLUMNS, extrasaction="ignore")
    w.writeheader()
    for r in results:
        if r["status"] != "ok":
            w.writerow(r)
            continue
        for levels, ev in r["eval"].items():
            w.writerow({**r, "levels": levels, **ev})
    atomic_write_bytes(out / "sweep.csv", buf.getvalue().encode())
    from passnav.studies.compare import seed_table, write_seed_table

    write_seed_table(seed_table(results), out / "seeds")


def publish_run(run: Path, sweep_out: Path | None, to: Path) -> None:
    """Copy a finished run's small files (:meth:`RunFolder.published_files`: never its
    checkpoints) to ``TO/RUN_NAME/`` and the sweep's summary files (``sweep_out``: None, not
    them) to ``TO/``: what a study commits."""
    RunFolder(run).publish(to)
    for name in ("sweep.json", "sweep.csv", "seeds.json", "seeds.csv", "seeds.md"):
        if sweep_out is not None and (sweep_out / name).exists():
            atomic_write_bytes(to / name, (sweep_out / name).read_bytes())
