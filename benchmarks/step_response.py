"""Step response of the quadrotor beside the sphere and a reference (PyFlyt 0.29's QuadX).

A lateral velocity command of 0.6 m/s (action +1) at the constant 0.4 m/s forward speed is held
1 s (two actions) and released for 3 s; every body is flown through the env's own world
(:class:`passnav.sim.world.World`, an empty scene), sampled every physics step. The reference
is read from ``docs/data/quadrotor/pyflyt_step_1s.csv`` (made by
``benchmarks/pyflyt_step_response.py`` in a venv of its own, PyFlyt's pins conflicting with
ours) when it is there. Writes a CSV of the passnav curves and a figure: lateral velocity and
roll against time.

    python benchmarks/step_response.py [--out docs/data/quadrotor/step_response]
"""

from __future__ import annotations

import argparse
import csv
import math
import os
from pathlib import Path

import numpy as np

from passnav.sim.camera import CameraConfig
from passnav.sim.drone import DroneConfig
from passnav.sim.world import World

REFERENCE = Path("docs/data/quadrotor/pyflyt_step_1s.csv")
HOLD, TOTAL, STEP = 1.0, 4.0, 0.6


def curve(drone: DroneConfig) -> np.ndarray:
    """(t, vy, roll_deg) rows (N, 3) of the 1 s lateral step, one per physics step (the
    sphere's roll is its attitude, zero: it does not tilt)."""
    world = World(drone.model_copy(update={"action_duration": 1.0 / (
        drone.quadrotor.physics_hz if drone.model == "quadrotor" else drone.physics_hz)}),
        CameraConfig())
    world.reset_drone(np.array([0.0, 0.0, 2.0]), np.array([drone.forward_speed, 0.0, 0.0]))
    dt = world.drone_cfg.action_duration
    rows = []
    for k in range(round(TOTAL / dt)):
        cmd = np.array([drone.forward_speed, STEP if k * dt < HOLD - 1e-9 else 0.0, 0.0])
        world.fly(cmd)
        rows.append(((k + 1) * dt, world.velocity[1], math.degrees(world.attitude[0])))
    world.close()
    return np.array(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/data/quadrotor/step_response")
    args = ap.parse_args()
    curves = {"quadrotor": curve(DroneConfig(model="quadrotor")), "sphere": curve(DroneConfig())}
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(f"{args.out}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["body", "t_s", "vy_mps", "roll_deg"])
        for body, rows in curves.items():
            for t, vy, roll in rows:
                w.writerow([body, f"{t:.4f}", f"{vy:.5f}", f"{roll:.4f}"])
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, layout="constrained")
    styles = {"quadrotor": ("tab:blue", "-"), "sphere": ("tab:orange", "--")}
    for body, rows in curves.items():
        colour, line = styles[body]
        ax1.plot(rows[:, 0], rows[:, 1], line, color=colour, label=f"passnav {body}")
        ax2.plot(rows[:, 0], rows[:, 2], line, color=colour, label=f"passnav {body}")
    if REFERENCE.exists():
        ref = np.genfromtxt(REFERENCE, delimiter=",", names=True)
        ax1.plot(ref["t_s"], ref["vy_mps"], ":", color="k", label="PyFlyt 0.29 QuadX (mode 6)")
        ax2.plot(ref["t_s"], ref["roll_deg"], ":", color="k", label="PyFlyt 0.29 QuadX (mode 6)")
    ax1.axhline(STEP, color="gray", lw=0.5)
    ax1.axvspan(0, HOLD, color="gray", alpha=0.1)
    ax2.axvspan(0, HOLD, color="gray", alpha=0.1)
    ax1.set_ylabel("lateral velocity, m/s")
    ax2.set_ylabel("roll, deg")
    ax2.set_xlabel("time, s (0.6 m/s commanded in the shaded second, then 0)")
    ax1.legend(fontsize=8)
    ax1.set_title("A 1 s lateral velocity step at 0.4 m/s forward")
    Path(f"{args.out}.png").write_bytes(figure_png(fig))
    q = curves["quadrotor"]
    for t in (0.5, 1.0):
        i = int(np.argmin(np.abs(q[:, 0] - t)))
        print(f"quadrotor at {t:.1f} s: vy {q[i, 1]:.3f} m/s, roll {q[i, 2]:+.2f} deg")
    print(f"quadrotor peak roll {q[:, 2].min():+.2f} deg accelerating, {q[:, 2].max():+.2f} "
          f"braking; wrote {args.out}.csv, {args.out}.png")


if __name__ == "__main__":
    main()
