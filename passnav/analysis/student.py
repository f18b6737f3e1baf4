"""Where a DAgger student's action departs from its teacher's: the error by flight phase, on
its own training corridors against fresh ones (issue 38's diagnosis; ``passnav analyze
student``).

The student (``RUN/checkpoints/final.pt``, deterministic) flies episodes of
``RUN/levels/train`` and of fresh corridors (episode k: corridor k mod n, reset seed k, calm,
the corridor's own step limit, the run's training env), and at every state its action is
compared with the label its teacher (``RUN``'s ``dagger.teacher``) gives there. Each state
falls in one phase:

- ``approach``: more than 1.5 m before the next wall's entry face (or past the last wall);
- ``near``: within 1.5 m of it;
- ``in next slab``: the drone's centre inside the next wall's slab;
- ``passed slab``: within the wall just passed, until its rear (half its length) is clear;
- ``blend``: the next metre after that (where the blend look-ahead slides the target, as a
  function of the distance flown since the slab: not in the camera's view).

Per phase (:func:`summary`): states, the mean squared error (both action components), its
share of the whole error, the RMS of the lateral error and of the lateral label, and the
**gain**: the slope of the student's lateral action on the teacher's (1: it steers as hard
as its teacher; below 1 it under-steers, what a regression to an ambiguous label does).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from passnav.core.errors import PassnavError
from passnav.envs.rollout import Actor, Start, fly_episodes, privileged
from passnav.evaluation.policies import PolicySpec, load_actor
from passnav.levels.model import discover_levels
from passnav.storage.run_folder import RunFolder

PHASES = ("approach", "near", "in next slab", "passed slab", "blend")
NEAR_M = 1.5
BLEND_M = 1.0

#: (phase, student action (2,), teacher label (2,)) of one state.
Row = tuple[str, np.ndarray, np.ndarray]


def phase(u) -> str:
    """The flight phase of the env's current state (see the module docstring)."""
    walls, p, j = u.level.walls, u.drone_position, u.passages_passed
    reach = u.config.drone.half_extent[0]
    if j:
        clear = walls[j - 1].x + walls[j - 1].thickness / 2 + reach
        if p[0] < clear:
            return "passed slab"
        if p[0] < clear + BLEND_M:
            return "blend"
    if j >= len(walls):
        return "approach"  # past the last wall, on to the exit
    w = walls[j]
    ahead = w.x - w.thickness / 2 - p[0]
    return "in next slab" if ahead < 0 else ("near" if ahead < NEAR_M else "approach")


class LabelledStudent:
    """The student's :class:`~passnav.envs.rollout.Actor` on ``env``: each state the teacher
    labels it first, then the student acts (deterministic); :attr:`rows` keeps the phase,
    the student's action as it gave it (unclipped) and the label of every state."""

    def __init__(self, teacher: Actor, student: Actor, env) -> None:
        self.teacher, self.student, self.env = teacher, student, env
        self.rows: list[Row] = []

    def __call__(self, obs: np.ndarray, generator: Any) -> np.ndarray:
        label = self.teacher(obs, None)
        action = self.student(obs, None)
        self.rows.append((phase(self.env.unwrapped), action, label))
        return action


def run_checkpoint(run: Path) -> tuple[Path, Any]:
    """A DAgger run folder's final checkpoint and its training config (one-line errors for a
    folder without one, or a run of another algorithm)."""
    from passnav.rl.checkpoint import policy_config
    from passnav.training.config import TrainConfig

    checkpoint = RunFolder(run).final_policy(".pt")
    if not checkpoint.is_file():
        raise PassnavError(f"{run}: not a finished run folder (no {checkpoint.relative_to(run)})")
    cfg = TrainConfig.model_validate(policy_config(checkpoint))
    if getattr(cfg, "dagger", None) is None:
        raise PassnavError(f"{checkpoint}: algo {cfg.algo!r}, not a DAgger run (it records "
                           "no dagger.teacher)")
    return checkpoint, cfg


def fly(run: Path, levels: str | Path, episodes: int,
        progress: Callable[[int], None] | None = None) -> list[Row]:
    """(phase, student action (2,), teacher label (2,)) of every state flown in ``episodes``
    episodes of ``levels``; ``progress(1)`` after each episode."""
    from passnav.envs.passage_nav import PassageNavEnv
    from passnav.teachers.scripted import ScriptedTeacher

    checkpoint, cfg = run_checkpoint(run)
    dirs = discover_levels(levels)
    student = load_actor(PolicySpec(checkpoint=str(checkpoint)))
    env = PassageNavEnv(level=[str(d) for d in dirs],
                        config={**cfg.env.model_dump(mode="json"), "max_steps": None})
    try:
        actor = LabelledStudent(privileged(ScriptedTeacher(cfg.dagger.teacher), env), student,
                                env)
        for k in range(episodes):
            fly_episodes(actor, env, [Start(k, seed=k, options={"level": k % len(dirs)})])
            if progress is not None:
                progress(1)
    finally:
        env.close()
    return actor.rows


def summary(rows: list[Row]) -> dict[str, dict]:
    """Per phase: states, share, mse, share of the error, lateral RMS of error and label, gain."""
    total = sum(float(((a - y) ** 2).sum()) for _, a, y in rows)
    out = {}
    for name in PHASES:
        sel = [(a, y) for p, a, y in rows if p == name]
        if not sel:
            continue
        a = np.array([s[0] for s in sel])
        y = np.array([s[1] for s in sel])
        sq = ((a - y) ** 2).sum(1)
        lat_y = y[:, 0]
        gain = float((a[:, 0] * lat_y).sum() / max((lat_y ** 2).sum(), 1e-12))
        out[name] = {"states": len(sel), "share": round(len(sel) / len(rows), 3),
                     "mse": round(float(sq.mean()), 4),
                     "share_of_error": round(float(sq.sum()) / max(total, 1e-12), 3),
                     "lateral_error_rms": round(float(np.sqrt(((a - y)[:, 0] ** 2).mean())), 3),
                     "lateral_label_rms": round(float(np.sqrt((lat_y ** 2).mean())), 3),
                     "gain": round(gain, 3)}
    return out



def table(result: dict[str, dict[str, dict]]) -> list[dict[str, Any]]:
    """``{set: summary(...)}`` as one row per set and phase, for the CSV."""
    return [{"set": name, "phase": ph, **r} for name, phases in result.items()
            for ph, r in phases.items()]


def plot(result: dict[str, dict[str, dict]], title: str) -> bytes:
    """Two panels, a bar per set in each phase: the mean squared error and the gain (the
    student's lateral action's slope on its teacher's label; 1 dashed). PNG bytes."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    sets = list(result)
    fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.6))
    width = 0.8 / max(len(sets), 1)
    for ax, key, label in ((axes[0], "mse", "mean squared error"),
                           (axes[1], "gain", "gain (lateral)")):
        for j, name in enumerate(sets):
            xs = [i + (j - (len(sets) - 1) / 2) * width for i in range(len(PHASES))]
            ax.bar(xs, [result[name].get(ph, {}).get(key, np.nan) for ph in PHASES], width,
                   label=name)
        ax.set_xticks(range(len(PHASES)), PHASES, fontsize=8)
        ax.set_ylabel(label)
    axes[1].axhline(1.0, color="0.5", ls="--", lw=0.8)
    axes[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return figure_png(fig, dpi=110)
