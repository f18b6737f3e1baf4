"""Where a PPO step's time goes, and what a faster forward or bf16 would buy, in one run.

Issue 18 asks for collection >= 0.8x the env alone and an update <= 0.75x SB3's. This
measures the parts those goals are made of, on one core, in one process:

  1. the rollout, instrumented: per collected step, the env's own ``step``, its resets
     (the vector env's autoreset, level loads included), the policy's batch-1
     ``ActorCritic.sample`` and the rest of the loop (buffer writes, conversions), beside the
     env alone with random actions;
  2. the batch-1 forward (features, actor mean and value) in three engines, alternated:
     torch eager (what the rollout runs), TorchScript traced and frozen, and ONNX Runtime
     with the weights baked in (needs ``passnav[export]``); and the collection ratio each
     would allow: env / (env + resets + forward + rest);
  3. one PPO minibatch step (forward, backward, fused Adam; minibatch 128) in float32 and
     under ``torch.autocast(bfloat16)``, alternated (bf16 is fast only on CPUs with AMX or
     AVX512-BF16; it changes the arithmetic, so it is not "identical settings").

    python benchmarks/rollout_costs.py --json docs/data/speed/rollout_costs.json

Medians of alternated repeats; the machine is shared, so read the ratios.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from train_throughput import env_steps_per_s, warmed_env  # noqa: E402

from passnav.algorithms.ppo.learner import PPO, make_vector_env  # noqa: E402
from passnav.algorithms.ppo.settings import PPOConfig  # noqa: E402
from passnav.rl.networks import ActorCritic  # noqa: E402
from passnav.rl.onnx_rollout import MeanAndValue, single_thread_session  # noqa: E402
from passnav.rl.seeding import seed_everything  # noqa: E402
from passnav.training.config import TrainConfig  # noqa: E402
from passnav.training.env_factory import default_env_factory  # noqa: E402


def per_call_ms(fn, calls: int) -> float:
    """Milliseconds per call of ``fn`` over ``calls`` calls."""
    start = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - start) / calls * 1e3


def alternated(fns: dict, calls: int, repeats: int) -> dict[str, float]:
    """Median ms per call of each of ``fns``, the engines alternated in every repeat."""
    for fn in fns.values():
        per_call_ms(fn, max(calls // 10, 1))  # warm up
    times: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            times[name].append(per_call_ms(fn, calls))
    return {name: statistics.median(t) for name, t in times.items()}


def forward_engines(stack: int, calls: int, repeats: int) -> dict:
    """Batch-1 forward, ms per call, per engine (uint8 obs (1, 1, 50, 50 * stack))."""
    policy = ActorCritic(stack).eval()
    obs = torch.randint(0, 256, (1, *policy.obs_shape), dtype=torch.uint8)
    module = MeanAndValue(policy).eval()
    with torch.no_grad():
        frozen = torch.jit.optimize_for_inference(torch.jit.freeze(torch.jit.trace(module, (obs,))))
    fns = {"torch_sample": lambda: policy.sample(obs),
           "torch_frozen": lambda: frozen(obs)}
    note = ""
    try:
        import onnxruntime as ort

        buf = io.BytesIO()
        torch.onnx.export(module, (obs,), buf, input_names=["obs"], dynamo=False)
        session = single_thread_session(buf.getvalue())
        x = obs.numpy()
        with torch.no_grad():
            mean, value = module(obs)
        out = session.run(None, {"obs": x})
        note = (f"onnxruntime {ort.__version__}: max |mean diff| "
                f"{float(np.abs(out[0] - mean.numpy()).max()):.1e}")
        fns["onnxruntime"] = lambda: session.run(None, {"obs": x})
    except Exception as exc:  # not installed: report the torch engines only
        note = f"onnxruntime not measured ({type(exc).__name__}: {exc})".splitlines()[0]
    with torch.no_grad():
        result = alternated(fns, calls, repeats)
    return {"ms_per_call": result, "note": note}


def env_alone_ms(env, steps: int) -> float:
    """ms per step of the env alone, random actions."""
    return 1e3 / env_steps_per_s(env, steps)


class Parts:
    """Timers around an object's methods: seconds spent in each, by key."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}

    def wrap(self, obj, name: str, key: str) -> None:
        inner = getattr(obj, name)
        self.seconds[key] = 0.0

        def wrapper(*args, **kwargs):
            start = time.perf_counter()
            out = inner(*args, **kwargs)
            self.seconds[key] += time.perf_counter() - start
            return out

        setattr(obj, name, wrapper)


def rollouts(engines: list[str], steps: int, repeats: int) -> dict:
    """PPO rollouts of ``steps`` steps (paper settings, one env) per engine, alternated with
    the env alone; per engine the median ms per step of each part and collection / env."""
    env, _ = warmed_env(default_env_factory(TrainConfig.model_validate(  # paper setting
        {"env": {"drone": {"model": "sphere"}}})), 0)  # levels/main, the sphere
    parts = Parts()
    parts.wrap(env, "step", "env_step")
    parts.wrap(env, "reset", "env_reset")
    trainers = {}
    for engine in engines:
        seed_everything(0)
        ppo = PPO(make_vector_env([lambda: env]), PPOConfig(
            n_steps=steps, total_timesteps=steps, torch_threads=1, rollout_engine=engine))
        forward = ppo.rollout_engine if engine != "torch" else ppo.policy
        parts.wrap(forward, "forward" if engine != "torch" else "sample", f"forward_{engine}")
        ppo._reset_envs()  # what learn() does first
        trainers[engine] = ppo
    runs: dict[str, list[dict]] = {engine: [] for engine in engines}
    alone = []
    for _ in range(repeats):
        alone.append(env_alone_ms(env, steps))
        for engine, ppo in trainers.items():
            for key in parts.seconds:
                parts.seconds[key] = 0.0
            start = time.perf_counter()
            ppo.collect_rollout()
            total = (time.perf_counter() - start) / steps * 1e3
            run = {"env_step": parts.seconds["env_step"] / steps * 1e3,
                   "env_reset": parts.seconds["env_reset"] / steps * 1e3,
                   "forward": parts.seconds[f"forward_{engine}"] / steps * 1e3, "total": total}
            run["rest_of_loop"] = total - run["env_step"] - run["env_reset"] - run["forward"]
            run["collection_over_env"] = alone[-1] / total
            runs[engine].append(run)
    return {"env_alone_ms_per_step": statistics.median(alone),
            "by_engine": {engine: {key: statistics.median(r[key] for r in rs) for key in rs[0]}
                          for engine, rs in runs.items()}}


def update_precisions(stack: int, batch: int, calls: int, repeats: int) -> dict:
    """One minibatch step (forward, backward, fused Adam), ms, float32 against bf16 autocast."""
    policy = ActorCritic(stack)
    optimizer = torch.optim.Adam(policy.parameters(), lr=3e-4, eps=1e-5, fused=True)
    obs = torch.randint(0, 256, (batch, *policy.obs_shape), dtype=torch.uint8)
    actions, targets = torch.randn(batch, 2), torch.randn(batch)

    def step(bf16: bool) -> None:
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            _, log_prob, entropy, value = policy.get_action_and_value(obs, actions)
            loss = -log_prob.mean() + (value.float() - targets).pow(2).mean() - 0.01 * entropy.mean()
        optimizer.zero_grad()
        loss.float().backward()
        optimizer.step()

    return alternated({"float32": lambda: step(False), "bfloat16_autocast": lambda: step(True)},
                      calls, repeats)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stack", type=int, default=3)
    parser.add_argument("--rollout-steps", type=int, default=1024)
    parser.add_argument("--forward-calls", type=int, default=1000)
    parser.add_argument("--update-calls", type=int, default=5)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--json", help="also write the figures to this JSON file")
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"load average before: {os.getloadavg()[0]:.2f} (timings are noisy on a busy machine)")

    engines = ["torch"]
    try:
        import onnxruntime  # noqa: F401

        engines.append("onnxruntime")
    except ImportError:
        print("onnxruntime not installed: the torch rollout only")
    rollout = rollouts(engines, args.rollout_steps, args.repeats)
    print(f"\nrollout, ms per collected step ({args.rollout_steps} steps x {args.repeats}, "
          "one env, one thread; medians)")
    print(f"  env alone (random actions) {rollout['env_alone_ms_per_step']:.3f}")
    keys = ("env_step", "env_reset", "forward", "rest_of_loop", "total", "collection_over_env")
    print("  " + "engine".ljust(12) + "".join(k.rjust(13) for k in keys[:-1]) + "  coll/env")
    for engine, row in rollout["by_engine"].items():
        print("  " + engine.ljust(12) + "".join(f"{row[k]:13.3f}" for k in keys[:-1])
              + f"  {row['collection_over_env']:8.2f}")

    forward = forward_engines(args.stack, args.forward_calls, args.repeats)
    print(f"\nbatch-1 forward alone, ms per call ({forward['note']})")
    for engine, ms in forward["ms_per_call"].items():
        print(f"  {engine:16s} {ms:7.3f}")

    update = update_precisions(args.stack, 128, args.update_calls, args.repeats)
    print("\nPPO minibatch step (128, forward + backward + fused Adam), ms")
    for name, ms in update.items():
        print(f"  {name:18s} {ms:8.1f}")
    print(f"  float32 / bf16   {update['float32'] / update['bfloat16_autocast']:8.2f}x")

    result = {"command": "python benchmarks/rollout_costs.py " + " ".join(sys.argv[1:]),
              "date": time.strftime("%Y-%m-%d"),
              "machine": f"{platform.platform()}, {os.cpu_count()} cores, CPU only",
              "torch": torch.__version__, "threads": 1, "stack": args.stack,
              "rollout": rollout, "forward": forward, "update_step_ms": update,
              "update_float32_over_bf16": update["float32"] / update["bfloat16_autocast"]}
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(result, indent=1) + "\n")
        print(f"\nwrote {args.json}")


if __name__ == "__main__":
    main()
