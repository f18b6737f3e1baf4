"""The teacher on the same episodes as `passnav eval` (episode k reset with seed SEED + k, so
the same corridor and start), written in the same JSON format (OUT.json / OUT.csv).

    python experiments/dagger/eval_teacher.py --closing-time 1.5 --sets 3 \
        --levels levels/main levels/gen1 levels/gen2 levels/heldout --out OUT
    python experiments/dagger/eval_teacher.py --wind 1.0 --tilt 0.1 --levels levels/heldout ...
"""

from __future__ import annotations

import argparse
import sys
import time

from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import per_level_summary, summarize, write_reports
from passnav.rl.episodes import evaluate_policy
from passnav.teachers import ScriptedTeacher, TeacherConfig


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--levels", nargs="+", required=True)
    ap.add_argument("--closing-time", type=float, default=1.5)
    ap.add_argument("--lookahead", choices=("next", "blend"), default="next")
    ap.add_argument("--sets", type=int, default=3)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--wind", type=float, default=0.0)
    ap.add_argument("--tilt", type=float, default=0.0)
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    teacher = ScriptedTeacher(TeacherConfig(closing_time=args.closing_time,
                                            lookahead=args.lookahead))
    summaries = []
    t0 = time.time()
    for levels in args.levels:
        env = PassageNavEnv(level=levels, config={"disturbances": {
            "wind_accel": args.wind, "camera_tilt_gain": args.tilt}})
        episodes = evaluate_policy(lambda obs, gen, env=env: teacher(env), env,
                                   args.sets * args.episodes, args.seed)
        env.close()
        summary = summarize(episodes, args.sets)
        summary["per_level"] = per_level_summary(episodes)
        summary.update(levels=levels, seed=args.seed, stochastic=False,
                       policy=f"teacher:{teacher.config.model_dump()}")
        summaries.append(summary)
        print(f"{levels}: success {summary['success']['mean']:.3f}", flush=True)
    meta = {"policy": "scripted teacher", "teacher": teacher.config.model_dump(),
            "sets": args.sets, "episodes": args.episodes, "seed": args.seed, "stochastic": False,
            "noise": 0.0, "wind": args.wind, "tilt": args.tilt, "seconds": time.time() - t0,
            "command": " ".join(["python", *sys.argv])}
    write_reports(summaries, args.out, meta)
    return 0


if __name__ == "__main__":
    sys.exit(main())
