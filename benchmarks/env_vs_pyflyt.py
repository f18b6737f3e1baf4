"""Env throughput side by side, in one run: passnav's sphere, passnav's quadrotor, PyFlyt.

Three envs, each stepped with random actions (resets counted) for --steps steps a round,
--rounds rounds interleaved (the order rotated every round); steps/s per round, then the
median and the best of each, and the ratios quad/sphere and quad/pyflyt (of the medians, of
the bests, and the median of each round's own ratio):

* ``sphere``: passnav/PassageNav-v0 (gym.make, default wrappers, 3-stack 50x50 gray,
  levels/main) with ``config={"drone": {"model": "sphere"}}`` (the default body until
  2026-12-25);
* ``quad``: the same with ``config={"drone": {"model": "quadrotor"}}``;
* ``pyflyt``: PyFlyt 0.29.0's PyFlyt/QuadX-Gates-v3 with a 50x50 camera.

Runs in a separate venv with PyFlyt, NOT in passnav's own (PyFlyt 0.29's pins want numpy<2);
nothing in passnav or its tests imports this file. Setup, from the passnav checkout:

    python3 -m venv /work/pyflyt-venv
    /work/pyflyt-venv/bin/pip install torch==2.13.0
    /work/pyflyt-venv/bin/pip install -c requirements-lock.txt .
    /work/pyflyt-venv/bin/pip install --no-deps PyFlyt==0.29.0
    /work/pyflyt-venv/bin/pip install numba wingman
    # passnav as committed (HEAD), not the work tree:
    rm -rf /tmp/passnav-head && mkdir /tmp/passnav-head && git archive HEAD | tar -x -C /tmp/passnav-head
    /work/pyflyt-venv/bin/pip install --no-deps --force-reinstall /tmp/passnav-head
    /work/pyflyt-venv/bin/python benchmarks/env_vs_pyflyt.py [--rounds 5] [--steps 1000]
        [--json docs/data/speed/env_vs_pyflyt.json]

Run from the checkout (levels/main is read from it). The JSON records whether the installed
passnav package is byte-for-byte the checkout's HEAD (``passnav_installed_is_head``).
PyFlyt 0.29.0's gates env looks for race_gate.urdf in the wrong folder; GATE points it at
the one the wheel ships. Successor of shared/bench/env_vs_pyflyt.py.
"""

from __future__ import annotations

import argparse
import datetime
import importlib.metadata
import io
import json
import os
import platform
import statistics
import subprocess
import tarfile
import time
import warnings

warnings.filterwarnings("ignore")

import gymnasium as gym  # noqa: E402
import PyFlyt  # noqa: E402
import PyFlyt.gym_envs  # noqa: E402,F401  (registers PyFlyt/*)
from pyflyt_step_response import machine  # noqa: E402  (benchmarks/ is on the path)

import passnav  # noqa: E402,F401  (registers passnav/PassageNav-v0)

GATE = os.path.join(os.path.dirname(PyFlyt.__file__), "models", "race_gate.urdf")
BARS = {"quad_over_sphere": 0.5, "quad_over_pyflyt": 2.0}


def make(name: str):
    if name == "sphere":
        # pinned: the default body is the quadrotor since 2026-12-25
        return gym.make("passnav/PassageNav-v0", level="levels/main", frame_stack=3,
                        config={"drone": {"model": "sphere"}})
    if name == "quad":
        return gym.make("passnav/PassageNav-v0", level="levels/main", frame_stack=3,
                        config={"drone": {"model": "quadrotor"}})
    env = gym.make("PyFlyt/QuadX-Gates-v3", camera_resolution=(50, 50))
    env.unwrapped.gate_obj_dir = GATE
    return env


def rate(env, steps: int, seed: int) -> tuple[float, int]:
    """Steps/s of `steps` random-action steps, resets included; and the resets."""
    env.action_space.seed(seed)
    env.reset(seed=seed)
    for _ in range(5):
        env.step(env.action_space.sample())
    resets = 0
    t = time.perf_counter()
    for _ in range(steps):
        _, _, te, tr, _ = env.step(env.action_space.sample())
        if te or tr:
            env.reset()
            resets += 1
    return steps / (time.perf_counter() - t), resets


def git(*args: str) -> bytes:
    return subprocess.run(["git", *args], capture_output=True, check=True).stdout


def installed_is_head() -> bool | None:
    """Whether every .py of HEAD's passnav/ is the installed package's, byte for byte."""
    try:
        tar = tarfile.open(fileobj=io.BytesIO(git("archive", "HEAD", "passnav")))
    except (OSError, subprocess.CalledProcessError):
        return None
    root = os.path.dirname(os.path.dirname(passnav.__file__))
    for m in tar.getmembers():
        if m.isfile() and m.name.endswith(".py"):
            path = os.path.join(root, m.name)
            if not os.path.exists(path) or open(path, "rb").read() != tar.extractfile(m).read():
                return False
    return True


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--json", default="docs/data/speed/env_vs_pyflyt.json")
    a = ap.parse_args()
    try:  # read before the run: HEAD may move while it runs
        commit = git("rev-parse", "--short", "HEAD").decode().strip()
    except (OSError, subprocess.CalledProcessError):
        commit = None
    is_head = installed_is_head()
    names = ["sphere", "quad", "pyflyt"]
    envs = {n: make(n) for n in names}
    rates: dict[str, list[float]] = {n: [] for n in names}
    resets: dict[str, int] = {n: 0 for n in names}
    load0 = os.getloadavg()
    for r in range(a.rounds):
        order = names[r % 3:] + names[:r % 3]
        for n in order:
            sps, k = rate(envs[n], a.steps, seed=r)
            rates[n].append(round(sps, 1))
            resets[n] += k
        print(f"round {r + 1}: " + ", ".join(f"{n} {rates[n][-1]:.0f}" for n in names), flush=True)
    load1 = os.getloadavg()
    for e in envs.values():
        e.close()
    med = {n: statistics.median(v) for n, v in rates.items()}
    best = {n: max(v) for n, v in rates.items()}
    ratios = {
        "median": {"quad_over_sphere": round(med["quad"] / med["sphere"], 3),
                   "quad_over_pyflyt": round(med["quad"] / med["pyflyt"], 3),
                   "sphere_over_pyflyt": round(med["sphere"] / med["pyflyt"], 3)},
        "best": {"quad_over_sphere": round(best["quad"] / best["sphere"], 3),
                 "quad_over_pyflyt": round(best["quad"] / best["pyflyt"], 3),
                 "sphere_over_pyflyt": round(best["sphere"] / best["pyflyt"], 3)},
        # each round's own ratio (its envs ran back to back), then their median: less
        # exposed to the load of other processes drifting between rounds
        "per_round_median": {
            f"{x}_over_{y}": round(statistics.median(
                p / q for p, q in zip(rates[x], rates[y])), 3)
            for x, y in (("quad", "sphere"), ("quad", "pyflyt"), ("sphere", "pyflyt"))},
    }
    out = {
        "envs": {
            "sphere": "passnav/PassageNav-v0, levels/main, frame_stack=3 (50x50 gray), "
                      "default wrappers, drone.model sphere",
            "quad": "the same with config={'drone': {'model': 'quadrotor'}}",
            "pyflyt": "PyFlyt/QuadX-Gates-v3, camera_resolution=(50, 50), gate_obj_dir fixed",
        },
        "method": f"random actions, resets counted, {a.steps} steps a round after 5 warm-up steps, "
                  f"{a.rounds} rounds interleaved (order rotated each round), one process",
        "steps_per_s": rates,
        "median_steps_per_s": {n: round(v, 1) for n, v in med.items()},
        "best_steps_per_s": best,
        "resets": resets,
        "ratios": ratios,
        "bars": {k: {"need": v, "median": ratios["median"][k], "met": ratios["median"][k] >= v}
                 for k, v in BARS.items()},
        "loadavg_1min_before_after": [round(load0[0], 2), round(load1[0], 2)],
        "machine": machine(),
        "versions": {
            "passnav": importlib.metadata.version("passnav"),
            "passnav_commit": commit,
            "passnav_installed_is_head": is_head,
            "PyFlyt": importlib.metadata.version("PyFlyt"),
            "pybullet": importlib.metadata.version("pybullet"),
            "gymnasium": importlib.metadata.version("gymnasium"),
            "numpy": importlib.metadata.version("numpy"),
            "python": platform.python_version(),
        },
        "command": "python benchmarks/env_vs_pyflyt.py (in the PyFlyt venv) "
                   f"--rounds {a.rounds} --steps {a.steps}",
        "date": datetime.date.today().isoformat(),
    }
    print(json.dumps({"median": out["median_steps_per_s"], "best": best, "ratios": ratios}, indent=1))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
