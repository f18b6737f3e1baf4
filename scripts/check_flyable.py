"""Fly a privileged teacher on levels, so "infeasible" is never mistaken for "unlearnable"
(passnav.teachers), and so a teacher setting is checked before a student learns from it.

    python scripts/check_flyable.py levels/heldout                     # every corridor of a set
    python scripts/check_flyable.py --generator experiments/whole_space/generator.yaml \
        --count 200 --training --seed 2024                             # what a training run sees
    python scripts/check_flyable.py levels/heldout --closing-time 1.5 --lookahead blend \
        --wind 1.0 --tilt 0.1                                          # a teacher, disturbed
    python scripts/check_flyable.py levels/heldout --closing-time 1.5 --lookahead blend \
        --wind 1.0 --drone quadrotor                                   # on the quadrotor

With ``--generator`` the levels are drawn as a curriculum draws them (``--training``: the
training seed stream, generator seed ``--seed``) into a temporary directory. Each level is
flown ``--starts`` times from random starts. Prints one line per failed flight and a summary,
writes ``--out`` (JSON) when given, and exits 1 when any flight failed. ``--closing-time``
and ``--lookahead`` choose the teacher (passnav.teachers.TeacherConfig; the defaults are the
historical full-gain feasibility pilot); ``--wind`` and ``--tilt`` turn the disturbances on.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import asdict
from pathlib import Path

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes
from passnav.core.models import load_yaml_model
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.model import discover_all, load_level
from passnav.levels.writers import write_level
from passnav.sim.bodies import body_names
from passnav.teachers import ScriptedTeacher, TeacherConfig, check_flyable


def _generated(path: Path, count: int, seed: int, training: bool, tmp: Path) -> list:
    cfg = load_yaml_model(GeneratorConfig, path).model_copy(update={"seed": seed})
    levels = []
    for i in range(count):
        level = layout(cfg, i, name=f"level_{i:04d}", training=training)
        write_level(level, tmp / level.name, with_map=False,
                    sphere_subdivisions=cfg.sphere_subdivisions)
        levels.append(load_level(tmp / level.name))
    return levels


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("levels", nargs="*", help="Level directories or sets.")
    ap.add_argument("--generator", type=Path, help="A GeneratorConfig YAML to sample from.")
    ap.add_argument("--count", type=int, default=100, help="Levels to sample (--generator).")
    ap.add_argument("--seed", type=int, default=0, help="Generator seed (--generator).")
    ap.add_argument("--training", action="store_true", help="Use the training seed stream.")
    ap.add_argument("--starts", type=int, default=3, help="Random starts per level.")
    ap.add_argument("--max-steps", type=int, default=None,
                    help="Episode step limit (default: the corridor's own, from its length).")
    ap.add_argument("--closing-time", type=float, default=0.5,
                    help="Teacher: seconds to close the offset (0.5: full gain).")
    ap.add_argument("--lookahead", choices=("next", "blend", "corner"), default="next",
                    help="Teacher: target after a wall is passed.")
    ap.add_argument("--blend-distance", type=float, default=1.0,
                    help="Teacher: metres of the blend (--lookahead blend).")
    ap.add_argument("--angle-gain", type=float, default=None,
                    help="Teacher: steer by the bearing far from a wall (TeacherConfig.angle_gain).")
    ap.add_argument("--drone", choices=body_names(), default="sphere",
                    help="The body (quadrotor: camera tilt is its own, --tilt must be 0).")
    ap.add_argument("--wind", type=float, default=0.0, help="Wind gust peak, m/s^2.")
    ap.add_argument("--tilt", type=float, default=0.0,
                    help="Camera roll per lateral acceleration, rad per m/s^2.")
    ap.add_argument("--out", type=Path, help="Write the flights as JSON.")
    args = ap.parse_args(argv)
    if bool(args.levels) == bool(args.generator):
        ap.error("give level directories or --generator, not both")
    t0 = time.perf_counter()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            if args.generator:
                levels = _generated(args.generator, args.count, args.seed, args.training,
                                    Path(tmp))
            else:
                levels = [load_level(d) for d in discover_all(args.levels)]
            teacher = ScriptedTeacher(TeacherConfig(closing_time=args.closing_time,
                                                    lookahead=args.lookahead,
                                                    blend_distance=args.blend_distance,
                                                    angle_gain=args.angle_gain))
            env_config = {"max_steps": args.max_steps,
                          "disturbances": {"wind_accel": args.wind,
                                           "camera_tilt_gain": args.tilt}}
            if args.drone != "sphere":
                env_config["drone"] = {"model": args.drone}
            flights = check_flyable(levels, args.starts, env_config=env_config, teacher=teacher)
    except PassnavError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    failed = [f for f in flights if not f.success]
    for f in failed:
        print(f"FAILED {f.level}: {f.walls} walls, passed {f.passages}, "
              f"{'collision' if f.collision else 'time limit'} after {f.steps} steps")
    walls = sorted({f.walls for f in flights})
    print(f"{len(flights) - len(failed)}/{len(flights)} scripted flights succeeded on "
          f"{len(levels)} levels ({walls[0]}-{walls[-1]} walls) in "
          f"{time.perf_counter() - t0:.0f} s")
    if args.out:
        data = {"source": args.generator and str(args.generator) or args.levels,
                "seed": args.seed, "training_stream": args.training, "starts": args.starts,
                "teacher": teacher.config.model_dump(), "drone": args.drone,
                "wind": args.wind, "tilt": args.tilt,
                "levels": len(levels), "succeeded": len(flights) - len(failed),
                "flights": [asdict(f) for f in flights]}
        atomic_write_bytes(args.out, json.dumps(data, indent=1).encode())
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
