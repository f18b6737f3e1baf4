"""The update's levers, each against the current code in one run (issue 47): one DAgger fit
minibatch (256 of the pilot's 50x150 uint8 stacks: forward, MSE, backward, Adam) and one PPO
minibatch of Table 1 (128: the actor-critic forward, PPO's loss, backward, the gradient clip,
fused Adam), on one torch thread, the levers alternated in every repeat, medians reported:

  fp32            the current code (run.precision fp32)
  bf16            the forward and loss under torch.autocast(bfloat16) (run.precision bf16)
  bf16 + channels_last   the same with the network and the batch in channels-last layout
  fp32 / bf16 + compile  torch.compile of the loss (``--compile``: about 90 s of compiling)

    python benchmarks/update_levers.py --compile --json docs/data/speed/update_levers.json
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from datetime import date
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from passnav.algorithms.dagger.learner import actor_loss, actor_parameters  # noqa: E402
from passnav.rl.networks import actor_critic_for  # noqa: E402

OBS = (1, 50, 150)


def dagger_step(batch: int):
    policy = actor_critic_for(OBS, 0.0)
    opt = torch.optim.Adam(actor_parameters(policy, False), lr=3e-4)
    x = torch.randint(0, 256, (batch, *OBS), dtype=torch.uint8)
    y = torch.rand(batch, 2) * 2 - 1

    def loss(xx):
        return actor_loss(policy, xx, y)

    return policy, opt, x, loss, None


def ppo_step(batch: int):
    policy = actor_critic_for(OBS, 0.0)
    opt = torch.optim.Adam(policy.parameters(), lr=7e-5, eps=1e-5, fused=True)
    x = torch.randint(0, 256, (batch, *OBS), dtype=torch.uint8)
    act, old_logp = torch.randn(batch, 2), torch.randn(batch) - 2
    adv, ret = torch.randn(batch), torch.randn(batch)

    def loss(xx):
        _, logp, ent, value = policy.get_action_and_value(xx, act)
        ratio = (logp.float() - old_logp).exp()
        a = (adv - adv.mean()) / (adv.std() + 1e-8)
        pg = torch.max(-a * ratio, -a * ratio.clamp(0.7, 1.3)).mean()
        return pg + ((value.float() - ret) ** 2).mean() - 0.0 * ent.float().mean()

    return policy, opt, x, loss, 0.5


LEVERS = {"fp32": (False, False, False), "bf16": (True, False, False),
          "bf16 + channels_last": (True, True, False)}
COMPILED = {"fp32 + compile": (False, False, True), "bf16 + compile": (True, False, True)}


def measure(make, batch: int, calls: int, repeats: int, levers: dict) -> dict[str, float]:
    policy, opt, x, loss, clip = make(batch)
    compiled = torch.compile(loss) if any(c for _, _, c in levers.values()) else None
    x_cl = x.contiguous(memory_format=torch.channels_last)

    def step(bf16: bool, cl: bool, comp: bool) -> None:
        policy.to(memory_format=torch.channels_last if cl else torch.contiguous_format)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            value = (compiled if comp else loss)(x_cl if cl else x)
        opt.zero_grad(set_to_none=True)
        value.backward()
        if clip is not None:
            torch.nn.utils.clip_grad_norm_(policy.parameters(), clip)
        opt.step()

    times: dict[str, list[float]] = {k: [] for k in levers}
    for lever in levers.values():  # warm: first calls (and compiling) are slow
        step(*lever)
        step(*lever)
    for _ in range(repeats):
        for k, lever in levers.items():
            t = time.perf_counter()
            for _ in range(calls):
                step(*lever)
            times[k].append((time.perf_counter() - t) / calls * 1e3)
    return {k: statistics.median(v) for k, v in times.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--compile", action="store_true", help="also torch.compile (slow)")
    ap.add_argument("--load", default="alone: the other core idle")
    ap.add_argument("--json", default="docs/data/speed/update_levers.json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    levers = {**LEVERS, **(COMPILED if args.compile else {})}
    out = {"ms_per_minibatch": {}, "ratio_to_fp32": {}}
    for name, make, batch in (("dagger_fit_256", dagger_step, 256),
                              ("ppo_minibatch_128", ppo_step, 128)):
        ms = measure(make, batch, args.calls, args.repeats, levers)
        out["ms_per_minibatch"][name] = ms
        out["ratio_to_fp32"][name] = {k: v / ms["fp32"] for k, v in ms.items()}
        for k, v in ms.items():
            print(f"{name:18s} {k:22s} {v:8.1f} ms  x{v / ms['fp32']:.2f}")
    out.update(machine=f"{platform.platform()}, torch {torch.__version__}, 1 thread, "
               f"capability {torch.backends.cpu.get_cpu_capability()}", load=args.load,
               date=str(date.today()), calls=args.calls, repeats=args.repeats,
               command="python benchmarks/update_levers.py " + " ".join(sys.argv[1:]))
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
