"""The rollout's policy forward on ONNX Runtime (``PPOConfig.rollout_engine: onnxruntime``).

A rollout step runs the policy at batch N (the number of envs; 1 in the paper's setting),
where torch's per-call cost dominates: here ONNX Runtime computes the same features, action
mean and value 2-3x faster (``benchmarks/rollout_costs.py``). The graph is exported once;
before each rollout :meth:`OnnxRollout.refresh` writes the policy's current weights into
its initializers and builds a new session (a few tens of ms, once per update). The mean
differs from torch's by float rounding (~1e-8); the action is then drawn by torch
(:meth:`ActorCritic.draw`), so the random stream is the torch engine's.

Needs the optional packages ``onnx`` and ``onnxruntime`` (``pip install "passnav[export]"``).
"""

from __future__ import annotations

import copy
import io
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from passnav.core.errors import PassnavError
from passnav.rl.networks import ActorCritic


def require_export_extra(module: str) -> Any:
    """Import ``module`` (onnx, onnxruntime), or a one-line error naming the extra."""
    try:
        return __import__(module)
    except ImportError:
        raise PassnavError(f"{module} is not installed: pip install \"passnav[export]\"") from None


def single_thread_session(model: str | Path | bytes) -> Any:
    """An onnxruntime InferenceSession on one CPU thread, from a file or serialized bytes."""
    ort = require_export_extra("onnxruntime")
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    source = model if isinstance(model, bytes) else str(model)
    return ort.InferenceSession(source, opts, providers=["CPUExecutionProvider"])


class MeanAndValue(nn.Module):
    """obs (B, C, H, W*stack) -> action mean (B, 2), value (B, 1): a rollout step's forward."""

    def __init__(self, policy: ActorCritic) -> None:
        super().__init__()
        self.policy = policy

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        p = self.policy
        features = p.features(obs)
        return p.actor_mean(features), p.critic(p.value_features(obs, features))


class OnnxRollout:
    """The forward of ``policy`` on ONNX Runtime, for observations of ``obs_dtype``.

    Args:
        policy: the trained ActorCritic; its weights are read at every :meth:`refresh`.
        obs_dtype: torch.uint8 or torch.float32, the env's observation dtype.
    """

    def __init__(self, policy: ActorCritic, obs_dtype: torch.dtype) -> None:
        onnx = require_export_extra("onnx")
        require_export_extra("onnxruntime")
        self.policy = policy
        # exported from a copy with distinct random weights: the exporter merges initializers
        # of equal value (the zero biases of a fresh network), which would tie them for good
        # (its own generator: the global torch stream, which draws the actions, is untouched)
        twin = copy.deepcopy(policy).cpu()
        generator = torch.Generator().manual_seed(0)
        with torch.no_grad():
            for tensor in twin.parameters():
                tensor.copy_(torch.randn(tensor.shape, generator=generator))
        dummy = torch.zeros((1, *policy.obs_shape), dtype=obs_dtype)
        buf = io.BytesIO()
        with warnings.catch_warnings():  # the legacy exporter's deprecation notice
            warnings.simplefilter("ignore", DeprecationWarning)
            torch.onnx.export(MeanAndValue(twin).eval(), (dummy,), buf, input_names=["obs"],
                              output_names=["mean", "value"], dynamic_axes={
                                  "obs": {0: "batch"}, "mean": {0: "batch"},
                                  "value": {0: "batch"}},
                              opset_version=17, dynamo=False)
        self._model = onnx.load_from_string(buf.getvalue())
        self._initializers = {init.name: init for init in self._model.graph.initializer}
        missing = sorted(set(self._weights()) - set(self._initializers))
        if missing:  # folded or renamed by the exporter: refresh could not update them
            raise RuntimeError(f"ONNX export lost the weights {missing}")
        self._np_dtype = np.uint8 if obs_dtype == torch.uint8 else np.float32
        self._session = None

    def _weights(self) -> dict[str, torch.Tensor]:
        """The forward's weights by graph name (log_std is not in the forward)."""
        return {f"policy.{name}": tensor for name, tensor in self.policy.state_dict().items()
                if name != "log_std"}

    def refresh(self) -> None:
        """Copy the policy's current weights into the graph and start a new session."""
        from onnx import numpy_helper

        for name, tensor in self._weights().items():
            self._initializers[name].CopyFrom(
                numpy_helper.from_array(tensor.detach().cpu().numpy(), name))
        self._session = single_thread_session(self._model.SerializeToString())

    def forward(self, obs: np.ndarray) -> tuple[torch.Tensor, torch.Tensor]:
        """obs (B, C, H, W*stack) in the env's dtype -> mean (B, 2), value (B,) as tensors."""
        if self._session is None:
            raise RuntimeError("OnnxRollout.refresh() must run before the first forward")
        mean, value = self._session.run(None, {"obs": np.asarray(obs, dtype=self._np_dtype)})
        return torch.from_numpy(mean), torch.from_numpy(value[:, 0])
