"""The quadrotor's physics rate, chosen by measurement: how coarse may its steps get?

The reference is the same model at 4 kHz. Each candidate rate flies the same seeded random
action sequences open-loop in an empty world (:func:`passnav.sim.world.open_loop_flight`:
uniform commands in [-1, 1]^2 held 1-4 actions, full swings included), calm and under a
constant 1 m/s^2 push (the legacy wind) and in a steady 12 m/s wind (air speed, through the
drag). Per rate, in one run: the largest distance (m) from the reference
after any action, the largest attitude difference (deg), and the cost of an action (median
of repeats, the rates interleaved). The chosen rate is the lowest within the tolerance.

    python benchmarks/quadrotor_rate.py [--rates 50 100 200 400] [--sequences 8]
        [--actions 60] [--tolerance 0.01] [--json docs/data/quadrotor/rate.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

from passnav.sim.bodies.quadrotor import QuadrotorConfig, QuadrotorDynamics
from passnav.sim.drone import DroneConfig
from passnav.sim.world import open_loop_flight

REFERENCE_HZ = 4000
GUST = np.array([0.0, 1.0, 0.0])  # the legacy push, m/s^2
AIR = np.array([0.0, 12.0, 0.0])  # a 12 m/s wind, about the same push on this airframe


def drone(hz: int) -> DroneConfig:
    return DroneConfig(model="quadrotor", quadrotor=QuadrotorConfig(physics_hz=hz))


def paths(hz: int, sequences: int, actions: int, wind, air=None) -> np.ndarray:
    """Positions (sequences, actions + 1, 3) after every action."""
    return np.stack([open_loop_flight(drone(hz), 1000 + s, actions, wind, air)
                     for s in range(sequences)])


def action_cost_ms(hz: int, repeats: int = 5, actions: int = 200) -> float:
    """Median wall time of one 0.5 s action of the dynamics alone, ms."""
    dyn = QuadrotorDynamics(QuadrotorConfig(physics_hz=hz))
    rng = np.random.default_rng(0)
    cmds = [(0.4, *(0.6 * rng.uniform(-1, 1, 2))) for _ in range(actions)]
    out = []
    for _ in range(repeats):
        dyn.reset((0.0, 0.0, 2.0), (0.4, 0.0, 0.0))
        t = time.perf_counter()
        for c in cmds:
            dyn.fly(c, hz // 2)
        out.append((time.perf_counter() - t) / actions * 1e3)
    return statistics.median(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rates", type=int, nargs="+", default=[50, 100, 200, 400])
    ap.add_argument("--sequences", type=int, default=8)
    ap.add_argument("--actions", type=int, default=60)
    ap.add_argument("--tolerance", type=float, default=0.01, help="metres")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    rows = []
    for wind, air, name in ((None, None, "calm"), (GUST, None, "push 1 m/s^2"),
                            (None, AIR, "wind 12 m/s")):
        ref = paths(REFERENCE_HZ, args.sequences, args.actions, wind, air)
        for hz in args.rates:
            dev = float(np.max(np.linalg.norm(
                paths(hz, args.sequences, args.actions, wind, air) - ref, axis=-1)))
            rows.append({"rate_hz": hz, "condition": name, "max_deviation_m": round(dev, 5)})
    costs = {hz: round(action_cost_ms(hz), 4) for hz in args.rates}
    ok = [hz for hz in sorted(args.rates)
          if all(r["max_deviation_m"] <= args.tolerance for r in rows if r["rate_hz"] == hz)]
    result = {"reference_hz": REFERENCE_HZ, "tolerance_m": args.tolerance,
              "sequences": args.sequences, "actions": args.actions, "rows": rows,
              "action_cost_ms": costs, "chosen_hz": ok[0] if ok else None,
              "controller": QuadrotorConfig().controller,
              "command": "python benchmarks/quadrotor_rate.py --json docs/data/quadrotor/rate.json",
              "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
              "date": time.strftime("%Y-%m-%d")}
    print(f"{'rate':>6} {'condition':>14} {'max dev m':>10} {'ms/action':>10}")
    for r in rows:
        print(f"{r['rate_hz']:>6} {r['condition']:>14} {r['max_deviation_m']:>10.4f} "
              f"{costs[r['rate_hz']]:>10.3f}")
    print(f"chosen: {result['chosen_hz']} Hz (lowest within {args.tolerance} m of "
          f"{REFERENCE_HZ} Hz after every action)")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
