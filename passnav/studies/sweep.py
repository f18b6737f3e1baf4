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
import itertools
import json
import os
import re
import signal
import threading
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, model_validator

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes
from passnav.core.models import StrictModel, load_model, load_yaml_model
from passnav.rl.run_folder import EVALUATION_FILES, FINAL, LAST, RunFolder
from passnav.studies.tables import ReportSpec


class EvalCondition(StrictModel):
    """One named evaluation of every finished run: level sets under one set of conditions.
    Its results are keyed ``NAME:LEVELS`` in ``result.json`` and written in full (with the
    difficulty bins) to ``RUN/eval_NAME.json`` / ``.csv``."""

    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$", description="Names the files and keys.")
    levels: list[str] = Field(
        min_length=1, description="Level dirs/sets; each is one evaluation. ``{run}`` stands "
        "for the run's directory (``{sweep}`` for the sweep's, where ``level_sets`` go): "
        "``{run}/levels/train`` is a DAgger run's training corridors "
        "(the train-test gap).")
    episodes: int = Field(100, ge=1, description="Episodes per evaluation set.")
    sets: int = Field(1, ge=1, description="Evaluation sets of `episodes` each.")
    seed: int = Field(0, ge=0, description="Seed of episode k is seed + k.")
    noise: float = Field(0.0, ge=0, le=1, description="Image-noise strength.")
    wind: float = Field(0.0, ge=0, description="Wind gust peak, m/s^2.")
    tilt: float = Field(0.0, ge=0, description="Camera roll per lateral acceleration.")
    max_steps: str | None = Field(None, description="Episode step limit: N, or auto (the "
                                  "corridor's own); default: the policy's training env.")
    drone: Literal["sphere", "quadrotor"] | None = Field(
        None, description="The body flown (default: the one the policy trained on; the "
        "teacher: the sphere).")
    speed: float | None = Field(
        None, gt=0, le=8, description="The speed scale K flown (drone.speed_scale; default: "
        "the policy's own, the teacher: 1).")
    checkpoint: str = Field(FINAL, pattern=r"^[A-Za-z0-9_.-]+$", description="The "
                            "checkpoint evaluated (in the run's checkpoints/, no suffix): "
                            "final, best, or update_NNNN (a run.snapshots copy).")


class SweepEval(StrictModel):
    """Deterministic evaluation of every finished run: ``levels`` (keyed by the level set in
    ``result.json``, as before conditions existed), then each of ``conditions``."""

    levels: list[str] = Field(default_factory=lambda: ["levels/main"],
                              description="Level dirs/sets; each is one evaluation.")
    episodes: int = Field(100, ge=1, description="Episodes per evaluation set.")
    sets: int = Field(1, ge=1, description="Evaluation sets of `episodes` each (the paper's "
                      "3 x 100 is sets 3); the figures are means over sets, with their std.")
    seed: int = Field(0, ge=0, description="Seed of episode k is seed + k.")
    conditions: list[EvalCondition] = Field(
        default_factory=list, description="Further named evaluations (noise, wind, tilt, "
        "other sets, the run's own training corridors).")

    @model_validator(mode="after")
    def _names_unique(self) -> SweepEval:
        names = [c.name for c in self.conditions]
        if len(set(names)) != len(names):
            raise ValueError(f"eval.conditions: duplicate names in {names}")
        return self


class LevelSetSpec(StrictModel):
    """A level set a study generates for itself: ``passnav generate`` options, in the format
    of ``levels.yaml`` (e.g. ``{args: [--shape, mixed, --count, "100", --seed, "9000"]}``)."""

    args: list[str] = Field(min_length=1)

    @model_validator(mode="after")
    def _options_parse(self) -> LevelSetSpec:
        from passnav.levels.shipped import generator_options

        try:
            generator_options(self.args)
        except (PassnavError, ValueError) as exc:
            raise ValueError(str(exc).split("\n")[0]) from None
        return self


class SweepRow(StrictModel):
    """One row of an explicit run list: a name, its dotted TrainConfig overrides, and
    optionally its own preset and run YAML (a study of arms, each one YAML)."""

    name: str = Field(min_length=1)
    overrides: dict[str, Any] = Field(default_factory=dict)
    preset: str | None = Field(None, description="This row's preset instead of the sweep's.")
    config: str | None = Field(None, description="This row's run YAML instead of the sweep's.")
    continues: str | None = Field(
        None, description="A run directory this row continues to the sweep's steps ({seed}: "
        "the seed): copied, without its evaluations, into the row's run folder on the first "
        "start, then resumed with its own config.yaml (e.g. runs/curriculum/runs/plr_s{seed}).")

    policy: str | list[str] | None = Field(
        None, description="A policy file this row evaluates instead of training one ({seed}: "
        "the seed; e.g. policies/paper_s2024/policy.pt), or several: an ensemble flying the "
        "mean of their actions. An evaluation study.")
    teacher: dict[str, Any] | None = Field(
        None, description="Evaluate the privileged scripted teacher with these settings "
        "(TeacherConfig fields, e.g. {closing_time: 1.5, lookahead: blend}) in the default "
        "env instead of training a policy.")

    @model_validator(mode="after")
    def _continues_alone(self) -> SweepRow:
        given = [k for k in ("continues", "policy", "teacher") if getattr(self, k) is not None]
        if given and (self.preset or self.config or self.overrides):
            raise ValueError(f"rows {self.name}: {given[0]} takes the run's own config; give "
                             "no preset, config or overrides")
        if len(given) > 1:
            raise ValueError(f"rows {self.name}: one of continues, policy, teacher")
        if self.teacher is not None:
            from passnav.teachers.config import TeacherConfig

            TeacherConfig(**self.teacher)  # a typo fails here, in one line
        return self


class SweepConfig(StrictModel):
    """A grid of training runs (see the module docstring)."""

    preset: str = Field("paper", description="Base preset: paper | fast | dagger_pilot | ... "
                        "(passnav.training.config.TRAIN_PRESETS).")
    config: str | None = Field(None, description="Run YAML applied over the preset.")
    base: dict[str, Any] = Field(default_factory=dict,
                                 description="Dotted overrides for every run.")
    grid: dict[str, list[Any]] = Field(default_factory=dict,
                                       description="Dotted key -> values; the cartesian product.")
    rows: list[SweepRow] = Field(default_factory=list,
                                 description="Explicit runs (combined with the grid).")
    seeds: list[int] = Field(default_factory=lambda: [2024, 2025], min_length=1)
    steps: int | None = Field(None, ge=1, description="Env steps per run (run.total_timesteps).")
    eval: SweepEval = Field(default_factory=SweepEval)
    backend: Literal["local", "ray"] = Field("local")
    workers: int | None = Field(None, ge=1, description="Runs at a time (default: CPU count).")
    address: str | None = Field(None, description="Ray cluster address (backend ray).")
    retries: int = Field(1, ge=0, description="Retries of a failed run.")
    run_name: str = Field(
        "{row}_s{seed}", description="Each run's directory name under OUT/runs (and PUBLISH): "
        "{row} is the row and grid label, {seed} the seed; a study of one row may drop {row}.")
    level_sets: dict[str, LevelSetSpec] = Field(
        default_factory=dict, description="Level sets the study generates once, before its "
        "runs, into OUT/levels/NAME; evaluations name them ``{sweep}/levels/NAME``.")
    report: ReportSpec | None = Field(
        None, description="The study's table: tests (CONDITION:LEVELS) and bars; `passnav "
        "report STUDY.yaml` writes it from the publish directory.")
    publish: str | None = Field(
        None, description="A directory (relative to the working directory, e.g. docs/data/X) "
        "that gets each finished run's small files (config, metrics, curves, evaluations, "
        "result.json; never checkpoints) in PUBLISH/NAME_sSEED/, and the sweep's seeds.*.")
    publish_summary: bool = Field(
        True, description="Copy the sweep's sweep.* and seeds.* to PUBLISH too; false where "
        "several sweeps publish their runs to one directory (they would overwrite each other's).")

    @model_validator(mode="after")
    def _names_unique(self) -> SweepConfig:
        names = [r.name for r in self.rows]
        if len(set(names)) != len(names):
            raise ValueError(f"rows: duplicate names in {names}")
        for key, values in self.grid.items():
            if not values:
                raise ValueError(f"grid.{key}: no values")
        try:
            named = self.run_name.format(row="r", seed=1) != self.run_name.format(row="r", seed=2)
        except (KeyError, IndexError, ValueError):
            named = False
        if not named:
            raise ValueError(f"run_name: {self.run_name!r} must name {{seed}} (and may name "
                             "{row}), nothing else")
        if self.report is not None:
            conditions = {c.name: c.levels for c in self.eval.conditions}
            for test in self.report.tests:
                name, levels = test.eval.split(":", 1)
                if levels not in conditions.get(name, ()) \
                        and name not in self.report.source_conditions():
                    raise ValueError(f"report.tests {test.name}: {test.eval!r} is not an "
                                     "evaluation of eval.conditions (CONDITION:LEVELS)")
            if self.publish is None:
                raise ValueError("report: needs publish (the directory it reads)")
        return self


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
        with _train_timer(folder):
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
        summary = _evaluate(policy, {}, levels, out, sets, spec.eval["episodes"],
                            spec.eval["seed"])
        evals[levels] = _eval_row(summary, sets)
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
        evals.update(_evaluate_condition(cond, this, out))
    return evals


def _evaluate(policy: Any, overrides: dict, levels: str, out: Path, sets: int, episodes: int,
              seed: int) -> dict[str, Any]:
    """One evaluation (one worker) of ``policy`` on ``levels`` (placeholders filled); a
    checkpoint flies the env it was trained in with ``overrides`` (``evaluate`` merges them),
    the teacher the env of ``overrides``."""
    from passnav.evaluation.evaluate import EvalRequest, evaluate

    summary, _ = evaluate(EvalRequest(policy, _placeholders(levels, out), sets=sets,
                                      episodes=episodes, seed=seed, workers=1, env=overrides))
    return summary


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


def _placeholders(levels: str, run: Path) -> str:
    """``{run}``: the run's directory; ``{sweep}``: the sweep's (``OUT``, two levels up)."""
    return levels.replace("{run}", str(run)).replace("{sweep}", str(run.parent.parent))


def generate_level_sets(cfg: SweepConfig, out: Path) -> None:
    """Generate each of ``cfg.level_sets`` into ``OUT/levels/NAME`` unless it is there (a set
    is written whole or not at all, so a kill never leaves half of one)."""
    from passnav.levels.shipped import generator_options
    from passnav.levels.writers import generate_set

    for name, spec in cfg.level_sets.items():
        target = out / "levels" / name
        if not target.is_dir():
            gen, count, with_map = generator_options(spec.args)
            generate_set(gen, target, count, with_map=with_map)


def _eval_row(summary: dict[str, Any], sets: int) -> dict[str, Any]:
    return {"success_rate": summary["success"]["mean"],
            "collision_rate": summary["collision"]["mean"],
            "reward": summary["reward"]["mean"], "length": summary["length"]["mean"],
            "sets": sets, "success_std_over_sets": summary["success"]["std"]}


def _evaluate_condition(cond: dict[str, Any], policy: Any, out: Path) -> dict[str, Any]:
    """One :class:`EvalCondition` of a run's ``policy`` (a PolicySpec): its rows, keyed
    ``NAME:LEVELS``; the full summaries (difficulty bins included) go to
    ``RUN/eval_NAME.json`` / ``.csv``."""
    from passnav.evaluation.evaluate import env_overrides, write_reports

    meta = {"policy": policy.label(), **({"teacher": policy.teacher} if policy.teacher else {}),
            **{k: cond[k] for k in ("sets", "episodes", "seed", "noise", "wind", "tilt",
                                    "max_steps")},
            **({"drone": cond["drone"]} if cond.get("drone") else {}),
            **({"speed": cond["speed"]} if cond.get("speed") else {}),
            "condition": cond["name"], "command": "passnav sweep (eval.conditions)"}
    done = _finished_condition(cond, out, meta, policy)
    if done is not None:
        return done
    overrides = env_overrides(cond["noise"], cond["wind"], cond["tilt"], cond["max_steps"],
                              "trained", cond.get("drone"), cond.get("speed"))
    rows, summaries = {}, []
    for levels in cond["levels"]:  # keyed as written ({run} kept), so seeds share a key
        summary = _evaluate(policy, overrides, levels, out, cond["sets"], cond["episodes"],
                            cond["seed"])
        summaries.append(summary)
        rows[f"{cond['name']}:{levels}"] = _eval_row(summary, cond["sets"])
    write_reports(summaries, RunFolder(out).eval_report(cond["name"]), meta)
    return rows


def _finished_condition(cond: dict[str, Any], out: Path, meta: dict[str, Any],
                        policy: Any) -> dict[str, Any] | None:
    """The rows of a condition a killed sweep already evaluated (the run's report of it with
    the same settings and level sets, newer than the policy's checkpoint), else None: a
    resumed sweep redoes only the evaluations it had not finished."""
    path = RunFolder(out).eval_file(cond["name"])
    if not path.is_file():
        return None
    if policy.checkpoint and path.stat().st_mtime < Path(policy.checkpoint).stat().st_mtime:
        return None  # the policy changed after it was evaluated
    data = json.loads(path.read_text())
    levels = [_placeholders(lv, out) for lv in cond["levels"]]
    if data.get("meta") != meta or [r.get("levels") for r in data["results"]] != levels:
        return None
    return {f"{cond['name']}:{lv}": _eval_row(summary, cond["sets"])
            for lv, summary in zip(cond["levels"], data["results"], strict=True)}


class _train_timer:
    """Adds this process's CPU seconds (user, system) and wall seconds spent training to the
    run's ``train_time.json`` (summed over resumes): the training cost of a run."""

    def __init__(self, folder: RunFolder) -> None:
        self.folder = folder

    def __enter__(self) -> _train_timer:
        import resource
        import time

        self.t0, self.r0 = time.monotonic(), resource.getrusage(resource.RUSAGE_SELF)
        return self

    def __exit__(self, *exc: object) -> None:
        import resource
        import time

        r1 = resource.getrusage(resource.RUSAGE_SELF)
        self.folder.add_train_time((self.r0.ru_utime, r1.ru_utime), (self.r0.ru_stime, r1.ru_stime),
                                   (self.t0, time.monotonic()), exc[0] is None)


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
    generate_level_sets(cfg, out)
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


def load_sweep_config(path: str | Path) -> SweepConfig:
    """A SweepConfig from YAML (unknown keys and bad values fail with one line)."""
    return load_yaml_model(SweepConfig, path)


class ReportFile(StrictModel):
    """A table of other studies' runs alone (no training, no evaluation of its own): the
    directory its files go to and its ``report:`` (whose rows are ``sources``)."""

    publish: str = Field(description="Where FILE.{csv,json,md,png} go.")
    report: ReportSpec


def load_report(path: str | Path) -> tuple[ReportSpec, Path, dict[str, dict], set[str]]:
    """``(spec, publish directory, the study's conditions, its own run folders' names)`` of
    a study YAML with ``report:``, or of a :class:`ReportFile` (no conditions, no runs of its
    own). Raises PassnavError (one line) on a bad file or a YAML without ``report:``."""
    from passnav.core.files import read_yaml

    raw = read_yaml(path)  # read once: a ReportFile, else a study
    if isinstance(raw, dict) and raw and set(raw) <= {"publish", "report"}:
        rep = load_model(ReportFile, raw, str(path))
        return rep.report, Path(rep.publish), {}, set()
    cfg = load_model(SweepConfig, raw, str(path))
    if cfg.report is None:
        raise PassnavError(f"{path}: no report: section (a study's table spec)")
    return (cfg.report, Path(cfg.publish), {c.name: c.model_dump() for c in cfg.eval.conditions},
            {spec.name for spec in expand(cfg, "runs")})
