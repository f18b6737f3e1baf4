"""The PPO runner's checkpoint format: ordinary passnav ``ActorCritic`` checkpoints
(:func:`passnav.rl.checkpoint.training_checkpoint`: the policy, the optimizer, the update, the
env steps, the run config, the RNG states, and the return's running statistics of
``ppo.norm_return``), so ``passnav eval``, noise-test, export and demo read them; their
``extra`` holds the best evaluation so far and a curriculum's scheduler state. Resume
(:func:`restore`) and fine-tuning from a policy file (:func:`init_from_policy`) read them back.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch

from passnav.core.errors import CheckpointError
from passnav.rl.checkpoint import load_policy, set_rng_state, training_checkpoint

if TYPE_CHECKING:  # the learner imports gymnasium's vector envs; a checkpoint does not
    from passnav.algorithms.ppo.learner import PPO


def make_checkpoint(ppo: PPO, config: dict, extra: dict | None = None) -> dict[str, Any]:
    """The checkpoint dict for the PPO trainer's current state."""
    return training_checkpoint(ppo.policy, ppo.optimizer, ppo.global_step, ppo.update, config,
                               extra, ppo.return_rms.state())  # ppo.norm_return's statistics


def restore(ppo: PPO, checkpoint: dict[str, Any], path: str | Path = "checkpoint") -> None:
    """Load model, optimizer, counters and RNG states into ``ppo`` (for resume)."""
    if tuple(checkpoint["meta"]["obs_shape"]) != tuple(ppo.policy.obs_shape):
        raise CheckpointError(
            f"{path}: checkpoint is for observations {tuple(checkpoint['meta']['obs_shape'])}, "
            f"the env gives {tuple(ppo.policy.obs_shape)}"
        )
    ppo.policy.load_state_dict(checkpoint["model"])
    ppo.optimizer.load_state_dict(checkpoint["optimizer"])
    ppo.global_step = int(checkpoint["global_step"])
    ppo.update = int(checkpoint["update"])
    if "return_rms" in checkpoint:  # absent in checkpoints written before norm_return
        ppo.return_rms.load_state(checkpoint["return_rms"])
    set_rng_state(checkpoint["rng"])


def init_from_policy(ppo: PPO, path: str, fresh: bool = True):
    """Fine-tuning: start ``ppo.policy`` from the weights of the policy file ``path``.

    With ``fresh`` (a new run), every weight of the network (CNN, actor, critic) is copied
    and ``log_std`` is set to ``ppo.config.log_std_init``; a run with ``separate_critic``
    starts its critic's CNN from the student's CNN. Nothing else changes (the optimiser,
    counters and env are the run's). On resume the checkpoint's weights stay.
    Returns the loaded policy, frozen, as the anchor of ``ppo.config.anchor_coef``.

    Raises:
        CheckpointError: unreadable file, or a network of another shape.
    """
    student = load_policy(path, ppo.device)
    if tuple(student.obs_shape) != tuple(ppo.policy.obs_shape):
        raise CheckpointError(f"{path}: --init policy takes observations "
                              f"{tuple(student.obs_shape)}, the env gives "
                              f"{tuple(ppo.policy.obs_shape)}")
    if fresh:
        state = student.state_dict()
        if ppo.policy.critic_features is not None and student.critic_features is None:
            # a separate critic starts from the student's CNN (a DAgger student has one)
            state.update({f"critic_features.{k}": v for k, v in
                          student.features.state_dict().items()})
        try:
            ppo.policy.load_state_dict(state)
        except RuntimeError as exc:
            raise CheckpointError(f"{path}: --init weights do not fit the run's network: "
                                  f"{str(exc).splitlines()[0]}") from None
        with torch.no_grad():
            ppo.policy.log_std.fill_(ppo.config.log_std_init)
    for p in student.parameters():
        p.requires_grad_(False)
    return student.eval()
