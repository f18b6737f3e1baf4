"""Where a policy fails: success per corridor of a level set, and at which wall it crashes.

    .venv/bin/python scripts/per_level_failures.py POLICY LEVELS [--episodes 200] [--out F.json]

Runs a deterministic ``passnav eval``-style evaluation (episode k uses seed k, its corridor
drawn from LEVELS) and groups the episodes by corridor: episodes, success rate, how many
passages the failed episodes had passed (k = crashed at wall k+1), and per wall the largest
lateral/vertical shift of its passage centre from the previous one (m). Prints one line per
corridor and writes them as JSON.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from passnav.core.files import atomic_write_bytes
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.levels.model import load_level


def per_level(policy: str, levels: str, episodes: int, workers: int,
              auto_step_limit: bool = False) -> list[dict]:
    env = {"max_steps": None} if auto_step_limit else {}
    summary, _ = evaluate(EvalRequest(PolicySpec(checkpoint=policy), levels, sets=1,
                                      episodes=episodes, seed=0, workers=workers, env=env))
    rows = []
    for name, stats in summary["per_level"].items():  # per corridor, sorted by name
        walls = load_level(Path(levels) / name, check_files=False).walls
        centres = [(w.passage.y, w.passage.z) for w in walls]
        shifts = [round(max(abs(a[0] - b[0]), abs(a[1] - b[1])), 2)
                  for b, a in zip(centres, centres[1:])]
        rows.append({"level": name, "walls": len(walls), "episodes": stats["episodes"],
                     "success": stats["success"],
                     "failed_after_passages": stats["failed_after_passages"],
                     "shapes": [w.passage.shape for w in walls],
                     "max_shift_from_previous_m": shifts})
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policy")
    ap.add_argument("levels")
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--auto-step-limit", action="store_true",
                    help="Step limit from each corridor's length (corridors longer than trained on).")
    args = ap.parse_args(argv)
    rows = per_level(args.policy, args.levels, args.episodes, args.workers, args.auto_step_limit)
    for r in rows:
        print(f"{r['level']}: {r['episodes']:3d} episodes, success {r['success']:.2f}, "
              f"failed after k passages {r['failed_after_passages']}, "
              f"shifts {r['max_shift_from_previous_m']}")
    if args.out is not None:
        meta = {"policy": args.policy, "levels": args.levels, "episodes": args.episodes,
                "seed": 0, "stochastic": False, "auto_step_limit": args.auto_step_limit}
        atomic_write_bytes(args.out, json.dumps({"meta": meta, "levels": rows}, indent=1).encode())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
