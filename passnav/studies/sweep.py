"""Sweeps: many training runs from one config, on this machine or a Ray cluster.

A :class:`SweepConfig` names a base (preset, run YAML, dotted overrides), the runs (a
cartesian ``grid`` of dotted overrides and/or an explicit list of ``rows``), the ``seeds``
and a step budget. Every (row, seed) is one run directory ``OUT/runs/NAME_sSEED``, trained
with :func:`passnav.training.train.train` and then evaluated deterministically with
:func:`passnav.evaluation.evaluate.evaluate` on ``eval.levels``; its summary goes to ``result.json`` in
the run directory and into ``OUT/sweep.json`` / ``OUT/sweep.csv``; ``OUT/seeds.{json,csv,md}``
(:mod:`passnav.studies.report`) gives every evaluation per seed, with the mean and the minimum.

* Each run is complete and resumable on its own: a run whose ``result.json`` has the
  requested budget is skipped, one with a checkpoint is resumed (also when the budget grew:
  it continues to the new budget), others start fresh.
* A run that raises is reported and retried once (resuming where it can); a run that fails
  twice is recorded with its error and never stops the others.
* Backends: ``local`` (one process per run, ``workers`` at a time, default one per core) and
  ``ray`` (``ray.remote`` tasks of one CPU each; ``address`` joins a running cluster, else a
  local Ray instance is started). Every run uses one torch thread and one env, so its
  numbers do not depend on the backend.
"""

from __future__ import annotations

import csv
import io
import json
import os
import signal
import threading
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes
from passnav.evaluation.conditions import eval_row, evaluate_condition, evaluate_levels
from passnav.levels.shipped import generate_sets
from passnav.rl.run_folder import EVALUATION_FILES, FINAL, LAST, RunFolder
from passnav.studies.grid import RunSpec, expand
from passnav.studies.schema import SweepConfig


def run_one(spec: RunSpec) -> dict[str, Any]:
    """Train (or resume, or skip) one run, evaluate it, write ``result.json``; in a worker."""
    import torch

    from passnav.evaluation.policies import PolicySpec
    from passnav.training.config import resolve_config
    from passnav.training.curves import read_metrics
    from passnav.training.registry import RUNNERS
    from passnav.training.train import train

    torch.set_num_threads(1)
    out = Path(spec.out)
    folder = RunFolder(out)
    if spec.policy is not None or spec.teacher is not None:
        return _evaluate_policy_row(spec, out)
    if spec.continues is not None:
        cfg = _continued_config(spec, out)
    else:
        cfg = resolve_config(spec.preset, spec.config, spec.overrides)
    budget = cfg.run.total_timesteps
    done = folder.read_result()
    if done is not None and done.get("budget") == budget:
        return done
    suffix = RUNNERS[cfg.algo].checkpoint.suffix
    final = folder.final_policy(suffix)
    trained = read_metrics(folder.metrics)[-1]["global_step"] if final.exists() else 0
    if not final.exists() or trained < budget:
        # a larger budget than the run had: it continues from its last checkpoint
        resumable = folder.checkpoint(LAST, suffix).exists()
        if out.exists() and not resumable:
            import shutil

            shutil.rmtree(out)  # started but never checkpointed: nothing to keep
        with folder.timing():
            train(cfg, out, resume=resumable, progress=False)
    rows = read_metrics(folder.metrics)
    last = rows[-1] if rows else {}
    result = {
        "name": spec.name, "row": spec.row, "seed": spec.seed, "status": "ok",
        "algo": cfg.algo, "frame_stack": cfg.env.frame_stack,
        "obs_mode": cfg.env.obs_mode, "steps": int(last.get("global_step", 0)),
        "final_policy_loss": last.get("policy_loss"), "final_value_loss": last.get("value_loss"),
        "final_rollout_success": last.get("success_rate"),
        "budget": budget, "eval": _evaluations(spec, out, PolicySpec(str(final))),
        "out": str(out),
        **folder.read_train_time(),
    }
    folder.write_result(result)
    return result


def _evaluate_policy_row(spec: RunSpec, out: Path) -> dict[str, Any]:
    """A ``policy`` or ``teacher`` row: its evaluations, in ``out``; no training."""
    from passnav.evaluation.policies import PolicySpec
    from passnav.rl.checkpoint import policy_config
    from passnav.rl.formats import PASSNAV_CHECKPOINT

    folder = RunFolder(out)
    done = folder.read_result()
    if done is not None:
        return done
    if spec.teacher is not None:
        policy = PolicySpec(scripted="teacher", teacher=spec.teacher)
        about: dict[str, Any] = {"algo": "teacher", "teacher": spec.teacher}
    else:
        for path in spec.policy:
            if not Path(path).is_file():
                raise PassnavError(f"rows policy: {path}: no such file")
        policy = PolicySpec(spec.policy[0], members=spec.policy[1:])
        passnav_file = spec.policy[0].endswith(PASSNAV_CHECKPOINT.suffix)
        conf = policy_config(spec.policy[0]) if passnav_file else {}
        env = conf.get("env", {})
        about = {"algo": conf.get("algo", "ppo" if conf else None), "policy": policy.label(),
                 "frame_stack": env.get("frame_stack"), "obs_mode": env.get("obs_mode", "gray")}
    out.mkdir(parents=True, exist_ok=True)
    result = {"name": spec.name, "row": spec.row, "seed": spec.seed, "status": "ok", **about,
              "budget": None, "out": str(out), "eval": _evaluations(spec, out, policy)}
    folder.write_result(result)
    return result


def _evaluations(spec: RunSpec, out: Path, policy: Any) -> dict[str, Any]:
    """Every evaluation of a run's ``policy`` (a PolicySpec: its final checkpoint, an
    ensemble or the teacher; ``eval.levels``, then each condition, which may name another
    checkpoint beside the final one), keyed as written."""
    from dataclasses import replace

    evals = {}
    sets = spec.eval.get("sets", 1)
    for levels in spec.eval["levels"]:  # keyed as written, so seeds share a key
        summary = evaluate_levels(policy, {}, levels, out, sets, spec.eval["episodes"],
                            spec.eval["seed"])
        evals[levels] = eval_row(summary, sets)
    for cond in spec.eval.get("conditions", []):
        checkpoint = cond.get("checkpoint", FINAL)
        this = policy
        if checkpoint != FINAL:
            if policy.checkpoint is None:
                raise PassnavError(f"eval.conditions {cond['name']}: checkpoint {checkpoint}: "
                                   "the teacher has no checkpoints")
            path = Path(policy.checkpoint).with_stem(checkpoint)
            if not path.exists():
                raise PassnavError(f"eval.conditions {cond['name']}: {path} does not exist (a "
                                   "snapshot needs its update in run.snapshots)")
            this = replace(policy, checkpoint=str(path))
        evals.update(evaluate_condition(cond, this, out))
    return evals


def _continued_config(spec: RunSpec, out: Path):
    """A ``continues`` row's config: the source run's, copied into ``out`` on the first start
    (its evaluations and result left behind), with the sweep's step budget."""
    import shutil

    from passnav.training.config import resolve_resume_config

    if not RunFolder(out).config.exists():
        src = Path(spec.continues)
        if not RunFolder(src).checkpoints.is_dir():
            raise PassnavError(f"rows continues: {src} holds no run to continue (run its "
                               "study first)")
        shutil.copytree(src, out, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns(*EVALUATION_FILES))
    budget = {k: v for k, v in spec.overrides.items() if k == "run.total_timesteps"}
    return resolve_resume_config(out, overrides=budget)


def _failed(spec: RunSpec, error: str, trace: str = "") -> dict[str, Any]:
    """The result of a run that raised (or whose worker died)."""
    return {"name": spec.name, "row": spec.row, "seed": spec.seed, "status": "failed",
            "error": error, "traceback": trace[-4000:]}


def _safe(spec: RunSpec) -> dict[str, Any]:
    """run_one, turning an exception into a failed result (so a worker never dies)."""
    try:
        return run_one(spec)
    except BaseException as exc:  # noqa: BLE001  (report every failure, then carry on)
        return _failed(spec, f"{type(exc).__name__}: {exc}",
                       "".join(traceback.format_exception(exc)))


def _local(specs: list[RunSpec], workers: int, submit_done: Callable) -> None:
    ctx = get_context("spawn")
    pool = ProcessPoolExecutor(workers, mp_context=ctx)
    try:
        pending = {pool.submit(_safe, s): s for s in specs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                spec = pending.pop(fut)
                try:
                    result = fut.result()
                except Exception as exc:  # the worker process itself died
                    result = _failed(spec, f"worker died: {exc}")
                if submit_done(spec, result):
                    pending[pool.submit(_safe, spec)] = spec
    except BaseException:
        # interrupted (Ctrl-C, SIGTERM): stop the runs too, so none is left orphaned; each
        # resumes from its last checkpoint on the next `passnav sweep`
        for proc in list(getattr(pool, "_processes", {}).values()):
            proc.terminate()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _ray(specs: list[RunSpec], workers: int, address: str | None, submit_done: Callable) -> None:
    try:
        import ray
    except ImportError:
        raise PassnavError("backend ray needs Ray: pip install 'passnav[ray]'") from None
    if not ray.is_initialized():
        ray.init(address=address, num_cpus=None if address else workers,
                 include_dashboard=False, log_to_driver=False)
    task = ray.remote(num_cpus=1, max_retries=0)(_safe)
    pending = {task.remote(s): s for s in specs}
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            spec = pending.pop(ref)
            retry = submit_done(spec, ray.get(ref))
            if retry:
                pending[task.remote(spec)] = spec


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

    def done(spec: RunSpec, result: dict[str, Any]) -> bool:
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

    workers = cfg.workers or os.cpu_count() or 1
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        if cfg.backend == "local":
            _local(specs, workers, done)
        else:
            _ray(specs, workers, cfg.address, done)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    ordered = [results[s.name] for s in specs]
    _write_summary(out, ordered)
    return ordered


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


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
    from passnav.studies.report import seed_table, write_seed_table

    write_seed_table(seed_table(results), out / "seeds")


def publish_run(run: Path, sweep_out: Path | None, to: Path) -> None:
    """Copy a finished run's small files (:meth:`RunFolder.published_files`: never its
    checkpoints) to ``TO/RUN_NAME/`` and the sweep's summary files (``sweep_out``: None, not
    them) to ``TO/``: what a study commits."""
    dest = to / run.name
    dest.mkdir(parents=True, exist_ok=True)
    for f in RunFolder(run).published_files():
        atomic_write_bytes(dest / f.name, f.read_bytes())
    for name in ("sweep.json", "sweep.csv", "seeds.json", "seeds.csv", "seeds.md"):
        if sweep_out is not None and (sweep_out / name).exists():
            atomic_write_bytes(to / name, (sweep_out / name).read_bytes())
