"""PyFlyt's QuadX lateral step response, recorded as a reference for passnav's quadrotor.

Runs in a separate venv with PyFlyt, NOT in passnav's own (PyFlyt 0.29's pins want numpy<2);
nothing in passnav or its tests imports this file. Setup:

    python3 -m venv /work/pyflyt-venv
    /work/pyflyt-venv/bin/pip install torch==2.13.0
    /work/pyflyt-venv/bin/pip install -c requirements-lock.txt .
    /work/pyflyt-venv/bin/pip install --no-deps PyFlyt==0.29.0
    /work/pyflyt-venv/bin/pip install numba wingman
    /work/pyflyt-venv/bin/python benchmarks/pyflyt_step_response.py [--out docs/data/quadrotor]

The flight: PyFlyt 0.29's ``Aviary`` with one QuadX (its cf2x airframe, 240 Hz physics,
120 Hz control, motor noise on, seeded through ``np_random``: Aviary takes ``seed=0`` for no
seed), spawned level at z = 1 m, in flight mode 6
(setpoint ``[vx, vy, vr, vz]``, ground-frame velocities; vz is held by a velocity loop only,
so z drifts: mode 6 has no height integral). It flies forward at vx = 0.4 m/s for a settle
period, then (t = 0 below) gets vy = 0.6 m/s with vx kept, held 3 s, then vy = 0 for 3 s.
A second run holds the step 1 s, then releases it (vy = 0) to t = 4 s. Sampled every 0.05 s
(every 6th control step).

Frames: PyFlyt's world is PyBullet's, ENU-style, z up; its x/y/z are taken as passnav's
x forward, y left, z up (docs/environment.md), both right-handed, so no sign flips.
``state[1]`` of a QuadX is (roll, pitch, yaw) from ``getEulerFromQuaternion`` (ZYX,
right-handed: a positive roll raises the +y side and tilts thrust to -y), the same
definition as passnav's ``info["attitude"]``; so a step to +y (left) rolls negative.
``state[2]`` is the velocity in the body frame; vy here is the world-frame velocity from
``getBaseVelocity`` (the ground velocity mode 6 tracks, and what passnav's
``info["velocity"]`` reports), and z is the base position.

Writes ``pyflyt_step.csv`` and ``pyflyt_step_1s.csv`` (t_s, vy_mps, roll_deg, z_m) and
``pyflyt_step.json`` (version, mode, commands, key figures, machine, date) into --out.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import importlib.metadata
import json
import os
import platform
import subprocess

import numpy as np
from PyFlyt.core import Aviary

MODE = 6
VX = 0.4
STEP_VY = 0.6
SETTLE_S = 3.0
SAMPLE_S = 0.05


def machine() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        name = next(line.split(":", 1)[1].strip() for line in out.splitlines()
                    if line.startswith("Model name"))
    except (OSError, StopIteration):
        name = platform.processor() or platform.machine()
    return f"{name}, {os.cpu_count()} cores, CPU only"


def fly(hold_s: float, total_s: float, seed: int = 0) -> list[tuple[float, float, float, float]]:
    """Rows (t, vy, roll deg, z) from the step's onset (t = 0) to total_s."""
    env = Aviary(start_pos=np.array([[0.0, 0.0, 1.0]]), start_orn=np.zeros((1, 3)),
                 drone_type="quadx", drone_options=dict(drone_model="cf2x"),
                 render=False, np_random=np.random.default_rng(seed))
    try:
        env.set_mode(MODE)
        dt = env.step_period                      # 1/120 s, one control step
        every = round(SAMPLE_S / dt)
        uav = env.drones[0]
        env.set_setpoint(0, np.array([VX, 0.0, 0.0, 0.0]))
        for _ in range(round(SETTLE_S / dt)):
            env.step()
        rows = []
        for k in range(round(total_s / dt) + 1):
            if k % every == 0:
                vel = env.getBaseVelocity(uav.Id)[0]
                pos = env.getBasePositionAndOrientation(uav.Id)[0]
                rows.append((k * dt, vel[1], float(np.degrees(uav.state[1][0])), pos[2]))
            vy = STEP_VY if k * dt < hold_s - 1e-9 else 0.0
            env.set_setpoint(0, np.array([VX, vy, 0.0, 0.0]))
            env.step()
        return rows
    finally:
        env.disconnect()


def write_csv(path: str, rows) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_s", "vy_mps", "roll_deg", "z_m"])
        for t, vy, roll, z in rows:
            w.writerow([f"{t:.2f}", f"{vy:.4f}", f"{roll:.3f}", f"{z:.4f}"])


def at(rows, t: float):
    return min(rows, key=lambda r: abs(r[0] - t))


def figures(rows, hold_s: float) -> dict:
    held = [r for r in rows if r[0] <= hold_s + 1e-9]
    after = [r for r in rows if r[0] > hold_s + 1e-9]
    peak = max(held, key=lambda r: abs(r[2]))
    brake = max(after, key=lambda r: r[2])
    return {
        "vy_mps_at_0.5s": round(at(rows, 0.5)[1], 3), "roll_deg_at_0.5s": round(at(rows, 0.5)[2], 2),
        "vy_mps_at_1s": round(at(rows, 1.0)[1], 3), "roll_deg_at_1s": round(at(rows, 1.0)[2], 2),
        "peak_roll_deg_during_step": round(peak[2], 2), "peak_roll_at_s": round(peak[0], 2),
        "peak_braking_roll_deg": round(brake[2], 2), "braking_roll_at_s": round(brake[0], 2),
        "roll_deg_0.5s_after_release": round(at(rows, hold_s + 0.5)[2], 2),
        "vy_mps_0.5s_after_release": round(at(rows, hold_s + 0.5)[1], 3),
        "vy_mps_peak_during_step": round(max(r[1] for r in held), 3),
        "z_m_start": round(rows[0][3], 3), "z_m_end": round(rows[-1][3], 3),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/data/quadrotor")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    runs = {"pyflyt_step.csv": (3.0, 6.0), "pyflyt_step_1s.csv": (1.0, 4.0)}
    info = {
        "pyflyt_version": importlib.metadata.version("PyFlyt"),
        "airframe": "QuadX, drone_model cf2x (PyFlyt's default), 240 Hz physics, 120 Hz control, "
                    "motor noise on",
        "mode": f"{MODE}: setpoint [vx, vy, vr, vz], ground-frame velocities; "
                "vz on a velocity loop only (no height integral)",
        "start": "level at (0, 0, 1) m, then vx = 0.4 m/s for 3 s before t = 0",
        "seed": a.seed,
        "frames": "PyFlyt's world x, y, z = passnav's x forward, y left, z up; roll from "
                  "getEulerFromQuaternion (right-handed about x, + raises the left side), so a +y "
                  "step rolls negative; vy world-frame",
        "sample_s": SAMPLE_S,
        "command": "python benchmarks/pyflyt_step_response.py (in a venv with PyFlyt)",
        "machine": machine(),
        "python": platform.python_version(),
        "date": datetime.date.today().isoformat(),
        "runs": {},
    }
    for name, (hold, total) in runs.items():
        rows = fly(hold, total, a.seed)
        write_csv(os.path.join(a.out, name), rows)
        info["runs"][name] = {
            "command": f"vx {VX} m/s throughout; vy {STEP_VY} m/s from t = 0 for {hold:g} s, "
                       f"then 0 to t = {total:g} s",
            **figures(rows, hold)}
        print(name, json.dumps(info["runs"][name]))
    with open(os.path.join(a.out, "pyflyt_step.json"), "w") as f:
        json.dump(info, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
