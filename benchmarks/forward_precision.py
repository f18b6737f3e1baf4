"""The cost of a float64 policy forward against float32, batch 1 (one evaluation action).

A float64 forward was considered to make evaluations agree across CPUs (docs/results.md,
"Reproducibility"); this prints its cost, interleaved with float32 in one run, median of
``--repeats`` timings of ``--calls`` forwards each, one torch thread.

    python benchmarks/forward_precision.py [--policy policies/dagger_s2025/policy.pt]
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from passnav.rl.checkpoint import load_policy


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policy", default="policies/dagger_s2025/policy.pt")
    ap.add_argument("--calls", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    torch.set_num_threads(1)
    p32 = load_policy(args.policy)
    p64 = load_policy(args.policy).double()
    x32 = torch.rand(1, *p32.obs_shape) * 2 - 1
    x64 = x32.double()
    times: dict[str, list[float]] = {"float32": [], "float64": []}
    with torch.no_grad():
        for _ in range(args.repeats):
            for name, pol, x in (("float32", p32, x32), ("float64", p64, x64)):
                t0 = time.perf_counter()
                for _ in range(args.calls):
                    pol.act(x, deterministic=True)
                times[name].append((time.perf_counter() - t0) / args.calls * 1e3)
    m32, m64 = statistics.median(times["float32"]), statistics.median(times["float64"])
    print(f"float32 {m32:.3f} ms, float64 {m64:.3f} ms a forward (median of {args.repeats}); "
          f"float64 / float32 = {m64 / m32:.2f}")


if __name__ == "__main__":
    main()
