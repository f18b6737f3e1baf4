"""The arithmetic of a training update: ``run.precision``, ``fp32`` or ``bf16``.

``bf16`` runs each update's forward pass and loss under ``torch.autocast(bfloat16)``: the
matmuls and convolutions (and so their backward) in bfloat16, the weights, the optimiser's
state and the loss's reductions in float32. It rounds differently from ``fp32``, so a run's
weights depend on it; the recorded config says which trained a policy (a config recorded
without ``run.precision`` trained in ``fp32``). Rollouts, the DAgger collection and every
evaluation run in float32 whatever the run's precision. On a CPU, bf16 is fast only where
the CPU has native bfloat16 arithmetic (AVX512-BF16 or AMX); elsewhere torch emulates it,
several times slower than fp32 (:func:`check_precision` says so).
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Literal

import torch

from passnav.core.errors import notice

Precision = Literal["fp32", "bf16"]
PRECISIONS: tuple[str, ...] = ("fp32", "bf16")
#: /proc/cpuinfo flags of native bfloat16 arithmetic on x86 (Intel and AMD).
BF16_FLAGS = ("avx512_bf16", "amx_bf16")


def cpu_has_bf16(cpuinfo: str | Path = "/proc/cpuinfo") -> bool | None:
    """True when the CPU reports native bfloat16 arithmetic, False when it does not, None when
    it cannot be read (not Linux)."""
    try:
        flags = Path(cpuinfo).read_text().split()
    except OSError:
        return None
    return any(f in flags for f in BF16_FLAGS)


def check_precision(precision: str, device: str | torch.device = "cpu",
                    cpuinfo: str | Path = "/proc/cpuinfo") -> None:
    """Refuse an unknown precision; for ``bf16`` on hardware without native bfloat16, a notice
    (the run goes on in bf16, as its config says, but slowly)."""
    if precision not in PRECISIONS:
        raise ValueError(f"run.precision must be one of {' | '.join(PRECISIONS)}, "
                         f"got {precision!r}")
    if precision != "bf16":
        return
    device = torch.device(device)
    if device.type == "cuda":
        if not torch.cuda.is_bf16_supported():
            notice(f"run.precision bf16: {device} has no native bfloat16; it trains slowly "
                   "(set run.precision: fp32)")
        return
    native = cpu_has_bf16(cpuinfo)
    if not native:
        what = "has no native bfloat16 (AVX512-BF16 or AMX)" if native is False else \
            "does not say whether it has native bfloat16"
        notice(f"run.precision bf16: this CPU {what}; torch emulates it, several times slower "
               "than fp32 (10x for the DAgger fit on an AVX2 CPU, docs/data/speed/"
               "dagger_costs.json): set run.precision: fp32 to train fast here")


def autocast(precision: str, device: str | torch.device = "cpu"):
    """The context of an update's forward pass and loss: bfloat16 autocast for ``bf16``, a
    no-op for ``fp32``."""
    if precision == "fp32":
        return contextlib.nullcontext()
    return torch.autocast(torch.device(device).type, dtype=torch.bfloat16)
