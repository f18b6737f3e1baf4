"""The quadrotor's contact queries: with the clearance test (a query only where a surface is
within reach, the default) against a query at every check, in one run (issue 47).

The scripted teacher flies `levels/heldout` episodes on the quadrotor (calm, uint8 frames);
episodes alternate between the two settings (the same seeds for both), and the median time of
an ``env.step`` is reported for each with their ratio. The flights are the same either way
(tests/test_quadrotor.py checks it, frames, collisions and positions).

    python benchmarks/contact_queries.py --json docs/data/speed/contact_queries.json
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

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from passnav.envs.passage_nav import PassageNavEnv  # noqa: E402
from passnav.teachers.scripted import ScriptedTeacher  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20, help="episodes per setting")
    ap.add_argument("--levels", default="levels/heldout")
    ap.add_argument("--load", default="alone: the other core idle")
    ap.add_argument("--json", default="docs/data/speed/contact_queries.json")
    args = ap.parse_args()
    env = PassageNavEnv(level=args.levels, config={"obs_dtype": "uint8"})
    teacher = ScriptedTeacher({"closing_time": 1.5, "lookahead": "blend"})
    times: dict[str, list[float]] = {"clearance": [], "every check": []}
    for ep in range(2 * args.episodes):
        name = "clearance" if ep % 2 == 0 else "every check"
        env.reset(seed=ep // 2)
        saved = env.world.body.clear
        if name == "every check":
            env.world.body.clear = None
        done = False
        while not done:
            action = teacher(env)
            t = time.perf_counter()
            _, _, term, trunc, _ = env.step(action)
            times[name].append(time.perf_counter() - t)
            done = term or trunc
        env.world.body.clear = saved
    env.close()
    med = {k: statistics.median(v) * 1e3 for k, v in times.items()}
    out = {"median_step_ms": med, "ratio": med["clearance"] / med["every check"],
           "steps": {k: len(v) for k, v in times.items()}, "levels": args.levels,
           "machine": platform.platform(), "load": args.load, "date": str(date.today()),
           "command": "python benchmarks/contact_queries.py " + " ".join(sys.argv[1:])}
    print(json.dumps(out, indent=1))
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
