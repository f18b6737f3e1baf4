"""Step response of the quadrotor (simple_flight) beside the 2026-12-24 quadrotor, the
sphere and a reference (PyFlyt 0.29's QuadX), with a table of the figures of
docs/environment.md.

A lateral velocity command of 0.6 m/s (action +1) at the constant 0.4 m/s forward speed is held
1 s (two actions) and released for 3 s; every body is flown through the env's own world
(:class:`passnav.sim.world.World`, an empty scene), sampled every physics step. The reference
is read from ``docs/data/quadrotor/pyflyt_step_1s.csv`` (made by
``benchmarks/pyflyt_step_response.py`` in a venv of its own, PyFlyt's pins conflicting with
ours) when it is there. Writes a CSV of the passnav curves, a figure (lateral velocity and roll
against time) and OUT_table.md / .json: vy at 0.5 s and 1 s, the 90 % rise time, the
overshoot, the peak lean while accelerating and the peak roll while braking, per body.

    python benchmarks/step_response.py [--out docs/data/quadrotor/step_response]
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
from pathlib import Path

import numpy as np

from passnav.sim.camera import CameraConfig
from passnav.sim.drone import DroneConfig
from passnav.sim.world import World

REFERENCE = Path("docs/data/quadrotor/pyflyt_step_1s.csv")
REFERENCE_HELD = Path("docs/data/quadrotor/pyflyt_step.csv")  # the step held 3 s
HOLD, TOTAL, STEP = 1.0, 4.0, 0.6


def curve(drone: DroneConfig, hold: float = HOLD) -> np.ndarray:
    """(t, vy, roll_deg) rows (N, 3) of the lateral step held ``hold`` s, one per physics
    step (the sphere's roll is its attitude, zero: it does not tilt)."""
    world = World(drone.model_copy(update={"action_duration": 1.0 / drone.sim_hz}),
                  CameraConfig())
    world.reset_drone(np.array([0.0, 0.0, 2.0]), np.array([drone.forward_speed, 0.0, 0.0]))
    dt = world.drone_cfg.action_duration
    rows = []
    for k in range(round(TOTAL / dt)):
        cmd = np.array([drone.forward_speed, STEP if k * dt < hold - 1e-9 else 0.0, 0.0])
        world.fly(cmd)
        rows.append(((k + 1) * dt, world.velocity[1], math.degrees(world.attitude[0])))
    world.close()
    return np.array(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/data/quadrotor/step_response")
    args = ap.parse_args()
    bodies = {"quadrotor": DroneConfig(model="quadrotor"),
              "quadrotor 2026-12-24": DroneConfig(
                  model="quadrotor", quadrotor={"controller": "passnav-2026-12-24"}),
              "sphere": DroneConfig()}
    curves = {body: curve(drone) for body, drone in bodies.items()}
    held = {body: curve(drone, TOTAL) for body, drone in bodies.items()}  # rise, overshoot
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
    styles = {"quadrotor": ("tab:blue", "-"), "quadrotor 2026-12-24": ("tab:green", "-."),
              "sphere": ("tab:orange", "--")}
    for body, rows in curves.items():
        colour, line = styles[body]
        ax1.plot(rows[:, 0], rows[:, 1], line, color=colour, label=f"passnav {body}")
        ax2.plot(rows[:, 0], rows[:, 2], line, color=colour, label=f"passnav {body}")
    if REFERENCE.exists():
        ref = np.genfromtxt(REFERENCE, delimiter=",", names=True)
        ax1.plot(ref["t_s"], ref["vy_mps"], ":", color="k", label="PyFlyt 0.29 QuadX (mode 6)")
        curves_ref = np.stack([ref["t_s"], ref["vy_mps"], ref["roll_deg"]], axis=1)
        long = np.genfromtxt(REFERENCE_HELD, delimiter=",", names=True)
        held_ref = np.stack([long["t_s"], long["vy_mps"], long["roll_deg"]], axis=1)
    else:
        curves_ref = held_ref = None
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
    rows = {body: figures(c, held[body]) for body, c in curves.items()}
    if curves_ref is not None:
        rows["PyFlyt 0.29 QuadX, mode 6"] = figures(curves_ref, held_ref)
    lines = ["| body | vy at 0.5 s / 1.0 s (m/s) | 90 % rise (s) | overshoot | peak lean / "
             "brake roll (deg) |", "|---|---|---|---|---|"]
    for body, f in rows.items():
        lines.append(f"| {body} | {f['vy_05']:.3f} / {f['vy_10']:.3f} | {f['t90']:.2f} | "
                     f"{f['overshoot']:+.0%} | {f['lean']:.1f} / {f['brake']:.1f} |")
    Path(f"{args.out}_table.md").write_text("\n".join(lines) + "\n")
    Path(f"{args.out}_table.json").write_text(json.dumps(
        {"command": "python benchmarks/step_response.py", "rows": rows}, indent=1) + "\n")
    print("\n".join(lines))
    print(f"wrote {args.out}.csv, {args.out}.png, {args.out}_table.md, {args.out}_table.json")


def figures(rows: np.ndarray, held: np.ndarray) -> dict[str, float]:
    """The step's figures from (t, vy, roll_deg) rows of the 1 s step: vy at 0.5 s and 1 s,
    the peak lean (accelerating, the first second) and brake roll (after); and from those
    of a step held 3 s or more, ``held``: the 90 % rise and the overshoot."""
    t, vy, roll = rows[:, 0], rows[:, 1], rows[:, 2]
    th, vh = held[:, 0], held[:, 1]

    def at(s: float) -> float:
        return float(np.interp(s, t, vy))

    hold = t <= HOLD + 1e-9
    rise = th[np.argmax(vh >= 0.9 * STEP)] if (vh >= 0.9 * STEP).any() else float("nan")
    return {"vy_05": at(0.5), "vy_10": at(1.0), "t90": float(rise),
            "overshoot": float(vh.max() / STEP - 1), "lean": float(-roll[hold].min()),
            "brake": float(roll[~hold].max())}


if __name__ == "__main__":
    main()
