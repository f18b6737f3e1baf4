"""Computational cost per stack size, like the paper's cost table.

For each stack size: median inference time at batch 1 (torch, and ONNX Runtime when
installed), decisions per second including rendering (env step + policy, the paper's FPS; the
policy flown by the rollout layer, episode after episode, resets included),
parameter count (without the log-std vector), and memory (parameters plus the activations of
one forward pass; on a GPU also torch's peak allocated memory).
"""

from __future__ import annotations

import itertools
import statistics
import time
from typing import Any

import numpy as np
import torch

from passnav.envs.rollout import RolloutHook, Start, fly_episodes
from passnav.rl.networks import ActorCritic, count_parameters, policy_actor


def activation_bytes(policy: ActorCritic, obs: torch.Tensor) -> int:
    """Bytes of every module output in one forward pass of the actor and critic (batch 1)."""
    total = 0

    def hook(_module, _inp, out):
        nonlocal total
        total += out.numel() * out.element_size()

    leaves = [m for m in policy.modules() if not list(m.children())]
    handles = [m.register_forward_hook(hook) for m in leaves]
    with torch.no_grad():
        policy.get_action_and_value(obs)
    for h in handles:
        h.remove()
    return total + obs.numel() * obs.element_size()


def time_calls(fn, calls: int, warmup: int = 50) -> float:
    """Median wall time of ``fn()`` in milliseconds over ``calls`` calls."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(calls):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e3


class _Clock(RolloutHook):
    """The time at the end of the rollout's first reset (``perf_counter``, s)."""

    t0: float | None = None

    def on_reset(self, env, obs, info) -> None:
        if self.t0 is None:
            self.t0 = time.perf_counter()


def bench_stack(stack: int, calls: int = 1000, decisions: int = 300, device: str = "cpu",
                levels: str = "levels/main", onnx: bool = True, seed: int = 0,
                threads: int = 1) -> dict[str, Any]:
    """Cost figures for one stack size (random weights: cost does not depend on them).

    ``threads``: torch CPU threads; 1 by default, as on a small onboard computer and because
    batch-1 inference gains nothing from more.
    """
    torch.set_num_threads(threads)
    torch.manual_seed(seed)
    policy = ActorCritic(stack).to(device).eval()
    obs = torch.zeros((1, *policy.obs_shape), device=device)
    sync = torch.cuda.synchronize if device.startswith("cuda") else (lambda: None)

    def infer():
        with torch.no_grad():
            policy.act(obs, deterministic=True)
        sync()

    if device.startswith("cuda"):
        torch.cuda.reset_peak_memory_stats()
    row: dict[str, Any] = {"stack": stack, "device": device,
                           "params": count_parameters(policy),
                           "inference_ms": time_calls(infer, calls)}
    params_bytes = sum(p.numel() * p.element_size() for p in policy.parameters())
    row["memory_mb"] = (params_bytes + activation_bytes(policy, obs)) / 2**20
    if device.startswith("cuda"):
        row["gpu_peak_mb"] = torch.cuda.max_memory_allocated() / 2**20
    if onnx:
        try:
            import tempfile

            from passnav.evaluation.export import export_onnx, onnx_act, onnx_session

            with tempfile.TemporaryDirectory() as tmp:
                path = export_onnx(policy.cpu(), f"{tmp}/actor.onnx")
                session = onnx_session(path)
                x = np.zeros((1, *policy.obs_shape), np.float32)
                row["onnx_ms"] = time_calls(lambda: onnx_act(session, x), calls)
            policy.to(device)
        except Exception as exc:  # onnx missing: report, do not fail the bench
            row["onnx_ms"] = float("nan")
            row["onnx_error"] = str(exc).splitlines()[0]
    from passnav.envs.passage_nav import PassageNavEnv

    env = PassageNavEnv(level=levels, frame_stack=stack)
    starts = itertools.chain([Start(0, seed)], (Start(k) for k in itertools.count(1)))
    clock = _Clock()  # from the end of the first reset, as the paper's FPS
    fly_episodes(policy_actor(policy, device), env, starts, step_budget=decisions,
                 hooks=[clock])
    row["decisions_per_s"] = decisions / (time.perf_counter() - clock.t0)
    env.close()
    return row


#: The paper's cost table (GTX 960M laptop): inference ms, FPS, parameters, VRAM MB.
#: Only the 3-stack figures are quoted in the text; parameter counts are Table 3's.
PAPER = {1: {"params": 277_603}, 2: {"params": 736_355},
         3: {"params": 1_129_571, "inference_ms": 20.55, "fps": 16.58, "vram_mb": 12.95},
         4: {"params": 1_522_787}, 5: {"params": 1_916_003}}


def write_bench(rows: list[dict[str, Any]], out: str, command: str) -> list[str]:
    """``OUT.json`` (the command, the rows and the paper's figures) and ``OUT.csv`` (a row per
    stack), atomically; their paths."""
    import csv
    import io
    import json

    from passnav.core.files import atomic_write_bytes, report_path

    atomic_write_bytes(report_path(out, ".json"), json.dumps(
        {"command": command, "rows": rows, "paper": PAPER}, indent=2).encode())
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=sorted({k for r in rows for k in r}))
    w.writeheader()
    w.writerows(rows)
    atomic_write_bytes(report_path(out, ".csv"), buf.getvalue().encode())
    return [str(report_path(out, ".json")), str(report_path(out, ".csv"))]
