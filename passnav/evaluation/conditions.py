"""A named evaluation condition of a run (:class:`EvalCondition`: level sets under one set
of conditions) flown by a policy and written into the run's folder as ``eval_NAME.json`` /
``.csv`` (:func:`evaluate_condition`), and read back when a killed sweep already flew it
(:func:`finished_condition`). A condition's rows (:func:`eval_row`) are keyed
``NAME:LEVELS``: ``{"success_rate", "collision_rate", "reward", "length", "sets",
"success_std_over_sets"}``, the means over its sets.

An :class:`EvalPlan` (a study's ``eval:``) is every evaluation of a run: plain level sets
(keyed by the level set alone), then its conditions; :func:`evaluate_plan` flies them all.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pydantic import Field, field_validator, model_validator

from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel, unique_names
from passnav.storage.run_folder import FINAL, RunFolder, snapshot_update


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
    wind: float = Field(0.0, ge=0, description="Legacy wind: gusts' peak push, m/s^2.")
    gust: float = Field(0.0, ge=0, le=40, description="Wind gusts' peak air speed, m/s, "
                        "felt through the body's drag (disturbances.gust_speed).")
    tilt: float = Field(0.0, ge=0, description="Camera roll per lateral acceleration.")
    max_steps: str | None = Field(None, description="Episode step limit: N, or auto (the "
                                  "corridor's own); default: the policy's training env.")
    drone: str | None = Field(
        None, description="The body flown, a registered body (passnav.sim.bodies; default: "
        "the one the policy trained on; the teacher: the sphere).")
    speed: float | None = Field(
        None, gt=0, le=8, description="The speed scale K flown (drone.speed_scale; default: "
        "the policy's own, the teacher: 1).")
    checkpoint: str = Field(FINAL, pattern=r"^[A-Za-z0-9_.-]+$", description="The "
                            "checkpoint evaluated (in the run's checkpoints/, no suffix): "
                            "final, best, or update_NNNN (a run.snapshots copy).")

    @field_validator("drone")
    @classmethod
    def _a_body(cls, value: str | None) -> str | None:
        from passnav.sim.bodies import body_class

        if value is not None:
            body_class(value)  # the registered bodies, or a clear error
        return value

    @model_validator(mode="after")
    def _one_wind(self) -> EvalCondition:
        if self.wind and self.gust:
            raise ValueError(f"gust: {self.gust:g} m/s and wind {self.wind:g} m/s^2 are two "
                             "wind models; give one")
        return self


class EvalPlan(StrictModel):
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
    def _names_unique(self) -> EvalPlan:
        unique_names([c.name for c in self.conditions], "eval.conditions")
        return self


def evaluate_plan(policy: Any, plan: dict[str, Any], out: Path) -> dict[str, Any]:
    """Every evaluation of an :class:`EvalPlan` (``plan``: its ``model_dump``) of a run's
    ``policy`` (a PolicySpec: its final checkpoint, an ensemble or the teacher; a condition
    may name another checkpoint beside the final one), keyed as written, so seeds share a
    key: ``{LEVELS or NAME:LEVELS: eval_row}``."""
    from dataclasses import replace

    evals = {}
    sets = plan.get("sets", 1)
    for levels in plan["levels"]:
        summary = evaluate_levels(policy, {}, levels, out, sets, plan["episodes"], plan["seed"])
        evals[levels] = eval_row(summary, sets)
    for cond in plan.get("conditions", []):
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


def evaluate_levels(policy: Any, overrides: dict, levels: str, out: Path, sets: int, episodes: int,
              seed: int) -> dict[str, Any]:
    """One evaluation (one worker) of ``policy`` on ``levels`` (placeholders filled); a
    checkpoint flies the env it was trained in with ``overrides`` (``evaluate`` merges them),
    the teacher the env of ``overrides``."""
    from passnav.evaluation.evaluate import EvalRequest, evaluate

    summary, _ = evaluate(EvalRequest(policy, placeholders(levels, out), sets=sets,
                                      episodes=episodes, seed=seed, workers=1, env=overrides))
    return summary


def placeholders(levels: str, run: Path) -> str:
    """``{run}``: the run's directory; ``{sweep}``: the sweep's (``OUT``, two levels up)."""
    return levels.replace("{run}", str(run)).replace("{sweep}", str(run.parent.parent))


def eval_row(summary: dict[str, Any], sets: int) -> dict[str, Any]:
    return {"success_rate": summary["success"]["mean"],
            "collision_rate": summary["collision"]["mean"],
            "reward": summary["reward"]["mean"], "length": summary["length"]["mean"],
            "sets": sets, "success_std_over_sets": summary["success"]["std"]}


def evaluate_condition(cond: dict[str, Any], policy: Any, out: Path) -> dict[str, Any]:
    """One :class:`EvalCondition` of a run's ``policy`` (a PolicySpec): its rows, keyed
    ``NAME:LEVELS``; the full summaries (difficulty bins included) go to
    ``RUN/eval_NAME.json`` / ``.csv``."""
    from passnav.evaluation.evaluate import env_overrides, write_reports

    meta = {"policy": policy.label(), **({"teacher": policy.teacher} if policy.teacher else {}),
            **{k: cond[k] for k in ("sets", "episodes", "seed", "noise", "wind", "tilt",
                                    "max_steps")},
            **({"drone": cond["drone"]} if cond.get("drone") else {}),
            **({"speed": cond["speed"]} if cond.get("speed") else {}),
            **({"gust_speed": cond["gust"]} if cond.get("gust") else {}),
            "condition": cond["name"], "command": "passnav sweep (eval.conditions)"}
    done = finished_condition(cond, out, meta, policy)
    if done is not None:
        return done
    overrides = env_overrides(cond["noise"], cond["wind"], cond["tilt"], cond["max_steps"],
                              "trained", cond.get("drone"), cond.get("speed"),
                              cond.get("gust", 0.0))
    rows, summaries = {}, []
    for levels in cond["levels"]:  # keyed as written ({run} kept), so seeds share a key
        summary = evaluate_levels(policy, overrides, levels, out, cond["sets"], cond["episodes"],
                            cond["seed"])
        summaries.append(summary)
        rows[f"{cond['name']}:{levels}"] = eval_row(summary, cond["sets"])
    write_reports(summaries, RunFolder(out).eval_report(cond["name"]), meta)
    return rows


def finished_condition(cond: dict[str, Any], out: Path, meta: dict[str, Any],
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
    levels = [placeholders(lv, out) for lv in cond["levels"]]
    if data.get("meta") != meta or [r.get("levels") for r in data["results"]] != levels:
        return None
    return {f"{cond['name']}:{lv}": eval_row(summary, cond["sets"])
            for lv, summary in zip(cond["levels"], data["results"], strict=True)}


def evaluate_policy_row(policy: tuple[str, ...] | None, teacher: dict[str, Any] | None,
                        plan: dict[str, Any], out: Path, ident: dict[str, Any]) -> dict[str, Any]:
    """A study row that evaluates, without training: the policy files ``policy`` (an
    ensemble when several) or the scripted teacher with settings ``teacher``, on every
    evaluation of ``plan`` (an :class:`EvalPlan` dump), into the folder ``out``. Returns (and
    writes as the folder's result) ``ident`` (name, row, seed) with the evaluations; a
    folder that holds a result already is not evaluated again."""
    from passnav.evaluation.policies import PolicySpec

    folder = RunFolder(out)
    done = folder.read_result()
    if done is not None:
        return done
    for path in policy or ():
        if not Path(path).is_file():
            raise PassnavError(f"rows policy: {path}: no such file")
    spec = (PolicySpec(scripted="teacher", teacher=teacher) if teacher is not None
            else PolicySpec(policy[0], members=policy[1:]))
    out.mkdir(parents=True, exist_ok=True)
    result = {**ident, "status": "ok", **spec.about(), "budget": None, "out": str(out),
              "eval": evaluate_plan(spec, plan, out)}
    folder.write_result(result)
    return result


def snapshot_conditions(conditions: dict[str, dict], levels: str) -> list[tuple[int, str, str]]:
    """``(update, CONDITION, LEVELS)`` of the ``conditions`` (dumps by name) that evaluate a
    snapshot checkpoint (``update_NNNN``) on ``levels``: a test's success over training."""
    out = []
    for name, cond in conditions.items():
        update = snapshot_update(cond.get("checkpoint", FINAL))
        if update is not None and levels in cond.get("levels", []):
            out.append((update, name, levels))
    return out
