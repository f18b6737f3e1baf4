"""Policies to evaluate: a checkpoint (read by its runner's format,
:func:`passnav.rl.formats.checkpoint_format`: ours or an SB3 ``.zip``) or a scripted
baseline.

:func:`load_actor` turns a :class:`PolicySpec` into ``act(obs, generator) -> action``, an
:class:`~passnav.envs.rollout.Actor` for :func:`passnav.rl.episodes.evaluate_policy` (the
rollout layer); a spec is small and picklable, so worker
processes rebuild the policy themselves.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from passnav.core.errors import PassnavError


@dataclass
class PolicySpec:
    """What a worker needs to rebuild the policy: a checkpoint path, or a scripted name."""

    checkpoint: str | None = None
    #: "collide" | "straight" | "random" (tests, baselines), or "teacher": the privileged
    #: scripted teacher, flying from the simulator's state (see :func:`teacher_actor`)
    scripted: str | None = None
    #: The forward pass's float type: "float32" (as trained; the committed figures) or
    #: "float64" (the same episodes on any CPU, measured; see networks.policy_actor).
    precision: str = "float32"
    #: Further checkpoints flown with ``checkpoint`` as one ensemble: the action is the mean
    #: of every pilot's deterministic action (each (2,)), all seeing the same frames.
    members: tuple[str, ...] = ()
    #: The teacher's settings (:class:`passnav.teachers.config.TeacherConfig` fields) when
    #: ``scripted`` is "teacher"; None: that config's defaults.
    teacher: dict | None = None

    @property
    def checkpoints(self) -> tuple[str, ...]:
        """Every checkpoint of the policy: ``checkpoint``, then ``members``."""
        return (self.checkpoint, *self.members) if self.checkpoint else ()

    def label(self) -> str:
        """How tables and reports name it: the file, or the files of an ensemble joined by
        " + ", each as :func:`passnav.core.files.shown_path` names it (relative to the current
        directory, a shipped pilot as ``passnav/data/policies/NAME/policy.pt``)."""
        from passnav.core.files import shown_path

        if self.checkpoint:
            return " + ".join(map(shown_path, self.checkpoints))
        return f"scripted:{self.scripted}"

    def about(self) -> dict[str, Any]:
        """How a study's result describes it: the teacher's settings, or the checkpoint's
        ``algo``, ``frame_stack`` and ``obs_mode`` from its recorded config (an SB3 ``.zip``
        records none) and its :meth:`label`."""
        if self.scripted == "teacher":
            return {"algo": "teacher", "teacher": self.teacher}
        from passnav.rl.checkpoint import policy_config
        from passnav.rl.formats import PASSNAV_CHECKPOINT

        passnav_file = str(self.checkpoint).endswith(PASSNAV_CHECKPOINT.suffix)
        conf = policy_config(self.checkpoint) if passnav_file else {}
        env = conf.get("env", {})
        return {"algo": conf.get("algo", "ppo" if conf else None), "policy": self.label(),
                "frame_stack": env.get("frame_stack"), "obs_mode": env.get("obs_mode", "gray")}


#: The forward pass's float types of :attr:`PolicySpec.precision`.
PRECISIONS = ("float32", "float64")


def load_actor(spec: PolicySpec):
    """A function ``act(obs (C, H, W) float32, generator or None) -> action (2,)``.

    ``generator`` is None for deterministic (mean) actions.
    """
    if spec.scripted is not None:
        if spec.scripted == "straight":
            return lambda obs, gen: np.zeros(2, np.float32)
        if spec.scripted == "collide":
            return lambda obs, gen: np.array([1.0, 1.0], np.float32)
        if spec.scripted == "random":
            return lambda obs, gen: gen.uniform(-1, 1, 2).astype(np.float32)
        if spec.scripted == "teacher":
            raise PassnavError("the teacher flies from the simulator's state, not from frames: "
                               "evaluate it with passnav eval --teacher (no --video)")
        raise PassnavError(f"unknown scripted policy {spec.scripted!r}")
    import torch

    torch.set_num_threads(1)
    if spec.precision not in PRECISIONS:
        raise PassnavError(f"precision: expected float32 or float64, got {spec.precision!r}")
    if spec.members:
        return ensemble_actor([_checkpoint_actor(c, spec.precision) for c in spec.checkpoints])
    return _checkpoint_actor(spec.checkpoint, spec.precision)


def _checkpoint_actor(checkpoint: str, precision: str):
    """The actor of a checkpoint, read by the format of the runner that wrote it."""
    from passnav.rl.formats import checkpoint_format

    return checkpoint_format(checkpoint).actor(str(checkpoint), precision)


def teacher_actor(spec: PolicySpec, env):
    """``act(obs, generator) -> action (2,)`` of the scripted teacher on ``env`` (it reads
    the drone's and the corridor's state, never the frames), for ``env`` alone; the env is
    made blind (no camera rendering: the teacher's flight is the same, ~15x cheaper)."""
    from passnav.envs.rollout import privileged
    from passnav.teachers.config import TeacherConfig
    from passnav.teachers.scripted import ScriptedTeacher

    teacher = ScriptedTeacher(TeacherConfig(**(spec.teacher or {})))
    env.blind = True
    return privileged(teacher, env)


def ensemble_actor(actors: list):
    """``act(obs (C, H, W), None) -> action (2,)``: the mean of the actors' deterministic
    actions. An ensemble does not sample (``--stochastic`` is refused)."""
    def act(obs, gen):
        if gen is not None:
            raise PassnavError("an ensemble flies the mean of its pilots' deterministic "
                               "actions; it has no stochastic policy (drop --stochastic)")
        return np.mean([a(obs, None) for a in actors], axis=0).astype(np.float32)

    return act


def episode_generator(spec: PolicySpec, seed: int, stochastic: bool):
    """The random generator of episode seed ``seed``: None for deterministic actions."""
    if not stochastic and spec.scripted != "random":
        return None
    if spec.scripted is not None:
        return np.random.default_rng(seed)
    import torch

    return torch.Generator().manual_seed(seed)
