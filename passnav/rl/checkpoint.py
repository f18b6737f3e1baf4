"""Checkpoints of an :class:`~passnav.rl.networks.ActorCritic` (PPO's and DAgger's): atomic
writes, ``weights_only`` loads, full training state for resume (each trainer's own save and
restore: :mod:`passnav.algorithms.ppo.checkpoint`, :mod:`passnav.algorithms.dagger.checkpoint`).

A checkpoint is a dict of tensors and plain containers (so ``torch.load(...,
weights_only=True)`` accepts it)::

    format       "passnav-ckpt-v1"
    model        ActorCritic state_dict
    optimizer    Adam state_dict
    global_step  int, env steps collected so far
    update       int, updates completed so far
    config       the run's resolved config (plain dict)
    rng          torch / numpy / python RNG states (tensors + ints)
    meta         {"stack": int, "obs_shape": [C, H, W], "torch_version": str}
    extra        plain dict for the trainer (e.g. best evaluation so far)
    return_rms   running statistics of the discounted return (mean, var, count floats)
"""

from __future__ import annotations

import io
import random
from pathlib import Path
from typing import Any

import numpy as np
import torch

from passnav.core.errors import CheckpointError, PassnavError  # noqa: F401  (CheckpointError: its old home)
from passnav.core.files import atomic_write_bytes
from passnav.rl.networks import ActorCritic

FORMAT = "passnav-ckpt-v1"
REQUIRED_KEYS = ("model", "optimizer", "global_step", "update", "config", "rng", "meta")
#: A policy file: the weights, config and meta of a checkpoint without the optimiser and RNG
#: state (a third of the size); what ``passnav eval`` needs and what the project ships.
POLICY_FORMAT = "passnav-policy-v1"
POLICY_KEYS = ("model", "global_step", "config", "meta")


def rng_state() -> dict[str, Any]:
    """The torch, numpy and python global RNG states as tensors and ints."""
    _, keys, pos, has_gauss, cached = np.random.get_state(legacy=True)
    version, py_state, gauss_next = random.getstate()
    return {
        "torch": torch.get_rng_state(),
        "numpy": {
            "keys": torch.from_numpy(keys.astype(np.int64)),
            "pos": int(pos),
            "has_gauss": int(has_gauss),
            "cached_gaussian": float(cached),
        },
        "python": {
            "version": version,
            "state": torch.tensor(py_state, dtype=torch.int64),
            "gauss_next": gauss_next,
        },
    }


def set_rng_state(state: dict[str, Any]) -> None:
    """Restore the states saved by ``rng_state``."""
    torch.set_rng_state(state["torch"])
    np_state = state["numpy"]
    np.random.set_state(
        (
            "MT19937",
            np_state["keys"].numpy().astype(np.uint32),
            np_state["pos"],
            np_state["has_gauss"],
            np_state["cached_gaussian"],
        )
    )
    py = state["python"]
    random.setstate((py["version"], tuple(int(x) for x in py["state"].tolist()), py["gauss_next"]))


def training_checkpoint(policy: ActorCritic, optimizer: torch.optim.Optimizer,
                        global_step: int, update: int, config: dict,
                        extra: dict | None = None,
                        return_rms: dict | None = None) -> dict[str, Any]:
    """The checkpoint dict of any trainer of an :class:`ActorCritic` (PPO, DAgger):
    weights, optimiser, counters (``update`` is the trainer's own: a PPO update, a DAgger
    round), config, RNG states and meta."""
    checkpoint = {
        "format": FORMAT,
        "model": policy.state_dict(),
        "optimizer": optimizer.state_dict(),
        "global_step": int(global_step),
        "update": int(update),
        "config": config,
        "rng": rng_state(),
        "meta": {
            "stack": policy.stack,
            "obs_shape": list(policy.obs_shape),
            "torch_version": str(torch.__version__),
        },
        "extra": extra or {},
    }
    if return_rms is not None:
        checkpoint["return_rms"] = return_rms
    return checkpoint


def write_checkpoint(checkpoint: dict[str, Any], path: str | Path) -> Path:
    """Write atomically: temp file in the same directory, fsync, os.replace, fsync dir."""
    buf = io.BytesIO()
    torch.save(checkpoint, buf)
    atomic_write_bytes(path, buf.getvalue())
    return Path(path)


def remove_stale_temp_files(directory: str | Path) -> None:
    """Delete temp files a killed write left behind (``.NAME.tmp``; SB3's ``.NAME.tmp.zip``)."""
    for pattern in (".*.tmp", ".*.tmp.*"):
        for tmp in Path(directory).glob(pattern):
            tmp.unlink(missing_ok=True)


def load_checkpoint(path: str | Path, map_location: str | torch.device = "cpu",
                    formats: tuple[str, ...] = (FORMAT,)) -> dict[str, Any]:
    """Load and check a checkpoint; raises CheckpointError with a one-line message.

    ``formats`` lists the accepted kinds: training checkpoints (resume) by default; policy
    files too for evaluation.
    """
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint")
    try:
        checkpoint = torch.load(path, map_location=map_location, weights_only=True)
    except Exception as exc:  # torch raises many types for a damaged or foreign file
        raise CheckpointError(f"{path}: not a readable checkpoint ({_reason(exc)})") from exc
    if not isinstance(checkpoint, dict) or checkpoint.get("format") not in formats:
        found = (
            checkpoint.get("format") if isinstance(checkpoint, dict) else type(checkpoint).__name__
        )
        raise CheckpointError(
            f"{path}: not a passnav checkpoint (format {found!r}, expected "
            f"{' or '.join(map(repr, formats))})"
        )
    required = POLICY_KEYS if checkpoint["format"] == POLICY_FORMAT else REQUIRED_KEYS
    missing = [key for key in required if key not in checkpoint]
    if missing:
        raise CheckpointError(f"{path}: checkpoint lacks {', '.join(missing)}")
    return checkpoint


def _reason(exc: Exception) -> str:
    """The informative line of a torch.load error, shortened."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    line = next((x for x in lines if "WeightsUnpickler error" in x), lines[0] if lines else "")
    return f"{type(exc).__name__}: {line}"[:160]


def load_policy(path: str | Path, device: str | torch.device = "cpu") -> ActorCritic:
    """An ActorCritic with the weights of a checkpoint, in eval mode (for evaluation)."""
    checkpoint = load_checkpoint(path, map_location=device, formats=(FORMAT, POLICY_FORMAT))
    channels, height, width = checkpoint["meta"]["obs_shape"]
    stack = checkpoint["meta"]["stack"]
    separate = any(k.startswith("critic_features.") for k in checkpoint["model"])
    policy = ActorCritic(stack=stack, height=height, width_per_frame=width // stack,
                         channels=channels, separate_critic=separate)
    try:
        policy.load_state_dict(checkpoint["model"])
    except RuntimeError as exc:
        raise CheckpointError(f"{path}: weights do not fit the network ({exc})") from exc
    return policy.to(device).eval()


def write_policy(checkpoint_path: str | Path, out: str | Path) -> Path:
    """Write the policy file (weights, config, meta) of a training checkpoint, atomically."""
    ckpt = load_checkpoint(checkpoint_path)
    policy = {"format": POLICY_FORMAT, **{key: ckpt[key] for key in POLICY_KEYS}}
    return write_checkpoint(policy, out)


def policy_config(path: str | Path) -> dict[str, Any]:
    """The training config stored in a checkpoint or policy file."""
    return load_checkpoint(path, formats=(FORMAT, POLICY_FORMAT))["config"]
