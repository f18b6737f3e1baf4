"""Where a DAgger round's time goes beyond collection, in one run on one core.

The wide pilot has a training budget of 20 CPU-minutes, and the supervised fit was ~75 % of a
round. This measures, alternated and repeated (the machine is noisy, so read the ratios):

  1. one imitation minibatch step (the CNN and actor head forward, backward, Adam) at batch
     256 (the pilot's) and 128, in float32 and under ``torch.autocast(bfloat16)`` (fast only
     on CPUs with AMX or AVX512-BF16; it changes the arithmetic);
  2. the dataset write at the end of a round: the whole aggregate as one ``.npz`` (the old
     format, rewritten every round) against that round's samples alone
     (``passnav.algorithms.dagger.checkpoint.save_round``, the current format).

    python benchmarks/dagger_costs.py --json docs/data/speed/dagger_costs.json
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import tempfile
import time
from datetime import date
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from passnav.algorithms.dagger.checkpoint import save_round  # noqa: E402
from passnav.algorithms.dagger.learner import AggregateDataset, actor_loss  # noqa: E402
from passnav.rl.networks import actor_critic_for  # noqa: E402

OBS = (1, 50, 150)  # 3 stacked 50x50 frames side by side, uint8 (the pilot's observation)


def _median_ms(fn, calls: int, repeats: int) -> list[float]:
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        out.append((time.perf_counter() - t0) / calls * 1e3)
    return out


def minibatch_steps(batches, calls: int, repeats: int) -> dict[str, float]:
    """Median ms of one fit step per (batch, dtype), the settings alternated per repeat."""
    policy = actor_critic_for(OBS, 0.0)
    opt = torch.optim.Adam([*policy.features.parameters(), *policy.actor_mean.parameters()],
                           lr=3e-4)
    rng = np.random.default_rng(0)
    data = {b: (torch.as_tensor(rng.integers(0, 256, (b, *OBS), dtype=np.uint8)),
                torch.as_tensor(rng.uniform(-1, 1, (b, 2)).astype(np.float32)))
            for b in batches}

    def step(b: int, bf16: bool) -> None:
        x, y = data[b]
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            loss = actor_loss(policy, x, y)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()

    keys = [(b, bf16) for b in batches for bf16 in (False, True)]
    times: dict[tuple, list[float]] = {k: [] for k in keys}
    for _ in range(repeats):
        for k in keys:
            step(*k)  # warm
            times[k] += _median_ms(lambda k=k: step(*k), calls, 1)
    return {f"batch{b}_{'bf16' if bf16 else 'float32'}": statistics.median(times[(b, bf16)])
            for b, bf16 in keys}


def dataset_writes(samples: int, per_round: int, repeats: int) -> dict[str, float]:
    """Median s of writing the whole aggregate of ``samples`` against one round's file."""
    rng = np.random.default_rng(1)
    data = AggregateDataset(OBS, 4096)
    data.add(rng.integers(0, 256, (samples, *OBS), dtype=np.uint8),
             rng.uniform(-1, 1, (samples, 2)))
    obs, labels = data.arrays()
    whole, one = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(repeats):
            t0 = time.perf_counter()
            data.save(Path(tmp) / "dataset.npz")
            t1 = time.perf_counter()
            save_round(tmp, 1, obs[:per_round], labels[:per_round])
            t2 = time.perf_counter()
            whole.append(t1 - t0)
            one.append(t2 - t1)
    return {"whole_aggregate_s": statistics.median(whole), "one_round_s": statistics.median(one),
            "samples": samples, "per_round": per_round}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--calls", type=int, default=10, help="minibatch steps per timing")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--samples", type=int, default=40_000,
                    help="aggregate size of the write timing (a round of a 100k run: 5k-100k)")
    ap.add_argument("--json", type=Path, help="also write the figures here")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    steps = minibatch_steps((256, 128), args.calls, args.repeats)
    writes = dataset_writes(args.samples, 5000, max(2, args.repeats // 2))
    print("imitation minibatch step, ms (median):")
    for k, v in steps.items():
        print(f"  {k:18s} {v:8.1f}")
    print(f"  batch 256 float32 / bf16   {steps['batch256_float32'] / steps['batch256_bf16']:.2f}x")
    print(f"  batch 256 / 128 (float32)  {steps['batch256_float32'] / steps['batch128_float32']:.2f}x")
    print(f"dataset write at {args.samples} samples: whole aggregate "
          f"{writes['whole_aggregate_s']:.2f} s, one round of 5000 {writes['one_round_s']:.2f} s")
    if args.json:
        payload = {"minibatch_ms": steps, "dataset_write": writes,
                   "machine": f"{platform.platform()}, {torch.get_num_threads()} torch thread",
                   "cpu_capability": torch.backends.cpu.get_cpu_capability(),
                   "date": date.today().isoformat(),
                   "command": "python benchmarks/dagger_costs.py " + " ".join(argv or sys.argv[1:])}
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(payload, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
