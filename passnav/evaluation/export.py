"""Deployment: the actor (observation -> mean action) as ONNX, for an onboard computer.

Needs the optional packages ``onnx`` (export) and ``onnxruntime`` (running it); they are
imported only here, so the rest of passnav works without them (``pip install
"passnav[export]"``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes
from passnav.envs.rollout import Actor
from passnav.rl.checkpoint import load_policy
from passnav.rl.networks import ActorCritic
from passnav.rl.onnx_rollout import require_export_extra, single_thread_session


class DeterministicActor(nn.Module):
    """obs (B, 1, H, W*stack) float32 -> mean action (B, 2), clipped to [-1, 1]."""

    def __init__(self, policy: ActorCritic):
        super().__init__()
        self.features, self.actor_mean = policy.features, policy.actor_mean

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.actor_mean(self.features(obs)).clamp(-1.0, 1.0)


def export_onnx(policy: ActorCritic | str | Path, out: str | Path, opset: int = 17) -> Path:
    """Write the deterministic actor of ``policy`` (or a checkpoint path) to ``out`` (.onnx)."""
    require_export_extra("onnx")
    if not isinstance(policy, ActorCritic):
        policy = load_policy(policy)
    actor = DeterministicActor(policy).eval()
    dummy = torch.zeros((1, *policy.obs_shape))
    import io

    buf = io.BytesIO()
    torch.onnx.export(actor, (dummy,), buf, input_names=["obs"], output_names=["action"],
                      dynamic_axes={"obs": {0: "batch"}, "action": {0: "batch"}},
                      opset_version=opset, dynamo=False)
    atomic_write_bytes(out, buf.getvalue())
    return Path(out)


def onnx_session(path: str | Path):
    """An onnxruntime InferenceSession (one thread) for an exported actor."""
    return single_thread_session(path)


def onnx_act(session, obs: np.ndarray) -> np.ndarray:
    """Actions (B, 2) for observations (B, 1, H, W*stack) float32."""
    return session.run(["action"], {"obs": obs.astype(np.float32)})[0]


def onnx_actor(session) -> Actor:
    """The exported actor of ``session`` as a rollout :class:`~passnav.envs.rollout.Actor`
    (:func:`passnav.envs.rollout.fly_episodes` flies it as it flies the torch policy):
    ``act(obs (1, H, W*stack), None) -> mean action (2,)`` float32. A uint8 observation is
    mapped to ``obs / 127.5 - 1`` first, as the CNN maps it. It has no stochastic policy."""
    def act(obs: np.ndarray, generator) -> np.ndarray:
        if generator is not None:
            raise PassnavError("an exported actor flies its mean action; it does not sample "
                               "(drop --stochastic)")
        x = np.asarray(obs)
        if x.dtype == np.uint8:
            x = x.astype(np.float32) / np.float32(127.5) - np.float32(1.0)
        return onnx_act(session, x[None])[0]

    return act
