"""Where and how a pilot fails on a body: per failed episode, the wall, its passage, the
bearing the pilot had to steer for, how far off the passage centre it hit, and how tilted.

    .venv/bin/python scripts/flight_failures.py POLICY LEVELS [--drone quadrotor]
        [--wind 1.0 | --gust 8] [--teacher] [--episodes 300] [--out F.json]

Flies the same deterministic episodes as ``passnav eval`` (episode k reset with seed k, the
policy's training env with ``--drone`` / ``--wind`` / ``--gust`` on top; ``--teacher``: the
policy's own privileged teacher, its recorded ``dagger.teacher``, in that env) and records every step's body
state from ``info`` (position (3,), velocity (3,), attitude (roll, pitch, yaw) (3,)). For a
failed episode (a collision, or the step limit) it writes:

- ``where``: ``exit edge`` (ended within the body's half length, plus 0.1 m, past the back
  face of the wall just flown through: it clipped that wall's exit edge), ``rim`` (ended at
  the entry face, or inside the slab, of the wall ahead: it hit the passage's rim),
  ``before the wall`` or ``after the last wall`` (other collisions, the step limit);
- ``wall``: the wall it failed at (1-based: the one clipped, else the one ahead) and its
  passage (shape, size m, opening m);
- ``shift_m``: the passage centre's (lateral, vertical) shift from the previous passage (the
  first wall: from the start);
- ``bearing_deg``: the passage centre's (lateral, vertical) bearing from the drone 2 m before
  the wall (atan of the offset over the distance): what the pilot had to steer for;
- ``distance_to_wall_m``: how far before the wall's centre it ended, and
  ``past_previous_wall_m``: how far past the back face of the wall just flown through (a
  body still within its own half-length of that face can clip that wall's exit edge);
- ``off_centre_m``: the drone's (lateral, vertical) offset from the passage centre at the
  end, and ``margin_m``: the opening's half-width minus the largest of the two (negative:
  the body's centre was outside the opening);
- ``tilt_deg``: roll and pitch at the end, and the largest |roll|, |pitch| of the last 2 s;
- ``speed_ms``: the lateral and vertical speeds at the end.

Every episode adds its largest |roll| and |pitch| and, per passage flown through, its
(lateral, vertical) offset from the centre at the wall's plane: the summary compares
failures with the flights that pass (medians, 95th percentiles).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.evaluation.evaluate import check_policy_matches, env_overrides
from passnav.evaluation.policies import PolicySpec, load_actor
from passnav.levels.model import discover_levels, load_level
from passnav.sim.bodies import body_names

#: Seconds before the end whose tilt counts as "the last moments".
TAIL_S = 2.0
#: Beyond the body's half length (m), what still counts as touching a wall's face or edge.
CLIP_MARGIN_M = 0.1
#: Distance before a wall (m) at which the bearing to its passage is read.
BEARING_AT_M = 2.0


def fly(policy: str, levels: str, episodes: int, drone: str | None, wind: float,
        gust: float = 0.0, teacher: bool = False, max_steps: str | None = None) -> dict:
    """Fly ``episodes`` deterministic episodes of ``policy`` (or, ``teacher``, of its recorded
    teacher); returns ``{"failures": [...], "summary": {}}``."""
    from passnav.envs.passage_nav import PassageNavEnv

    env_kwargs = check_policy_matches(policy, env_overrides(wind=wind, drone=drone, gust=gust,
                                                                 max_steps=max_steps))
    discover_levels(levels)
    env = PassageNavEnv(level=[levels], **env_kwargs)
    if teacher:
        from passnav.evaluation.policies import teacher_actor
        from passnav.rl.checkpoint import policy_config

        recorded = policy_config(policy).get("dagger") or {}
        if "teacher" not in recorded:
            raise SystemExit(f"{policy}: no dagger.teacher recorded (not a DAgger pilot)")
        act = teacher_actor(PolicySpec(scripted="teacher", teacher=recorded["teacher"]), env)
    else:
        act = load_actor(PolicySpec(checkpoint=policy))
    dt = env.config.drone.action_period
    reach = env.config.drone.half_extent[0]  # the body's half length along x, m
    tail = max(1, round(TAIL_S / dt))
    failures, max_tilts, pass_offsets = [], [], []
    layouts = {}
    try:
        for k in range(episodes):
            obs, info = env.reset(seed=k)
            if info["level"] not in layouts:  # each corridor's level.yaml read once
                layouts[info["level"]] = load_level(Path(levels) / info["level"],
                                                    check_files=False)
            walls = layouts[info["level"]].walls
            track = [info]
            while True:
                obs, _, term, trunc, info = env.step(act(obs, None))
                track.append(info)
                if term or trunc:
                    break
            pos = np.array([t["position"] for t in track])
            att = np.degrees(np.array([t["attitude"] for t in track]))
            vel = np.array([t["velocity"] for t in track])
            max_tilts.append(np.abs(att[:, :2]).max(axis=0))
            for w in walls[:info["passages_passed"]]:  # the offset where it crossed the wall
                i = int(np.searchsorted(pos[:, 0], w.x))
                i = min(max(i, 1), len(pos) - 1)
                f = (w.x - pos[i - 1, 0]) / max(pos[i, 0] - pos[i - 1, 0], 1e-9)
                at = pos[i - 1] + f * (pos[i] - pos[i - 1])
                pass_offsets.append([at[1] - w.passage.y, at[2] - w.passage.z])
            if info["is_success"]:
                continue
            j = info["passages_passed"]
            end = pos[-1]
            last = walls[j - 1] if j else None  # the wall just flown through, if any
            past = None if last is None else float(end[0] - last.x - last.thickness / 2)
            if past is not None and past < reach + CLIP_MARGIN_M:
                where, w = "exit edge", last  # its rear still within the wall just passed
            elif j == len(walls):
                where, w = "after the last wall", last
            else:
                w = walls[j]
                near = w.x - end[0] < w.thickness / 2 + reach + CLIP_MARGIN_M
                where = "rim" if near else "before the wall"
            i_w = walls.index(w)
            prev = ((walls[i_w - 1].passage.y, walls[i_w - 1].passage.z) if i_w
                    else (pos[0, 1], pos[0, 2]))
            before = pos[pos[:, 0] <= w.x - BEARING_AT_M]
            ref = before[-1] if len(before) else pos[0]
            dist = max(w.x - ref[0], 1e-6)
            off = (float(end[1] - w.passage.y), float(end[2] - w.passage.z))
            half = w.passage.opening(w.thickness) / 2
            failures.append({
                "episode": k, "level": info["level"], "collision": bool(info["collision"]),
                "where": where, "wall": i_w + 1, "walls": len(walls),
                "shape": w.passage.shape, "size": round(w.passage.size, 3),
                "opening": round(2 * half, 3),
                "shift_m": [round(float(w.passage.y - prev[0]), 3), round(float(w.passage.z - prev[1]), 3)],
                "bearing_deg": [round(math.degrees(math.atan2(w.passage.y - ref[1], dist)), 1),
                                round(math.degrees(math.atan2(w.passage.z - ref[2], dist)), 1)],
                "distance_to_wall_m": round(float(w.x - end[0]), 3),
                "past_previous_wall_m": None if past is None else round(past, 3),
                "off_centre_m": [round(off[0], 3), round(off[1], 3)],
                "margin_m": round(half - max(abs(off[0]), abs(off[1])), 3),
                "tilt_deg": np.round(att[-1, :2], 1).tolist(),
                "tail_max_tilt_deg": np.round(np.abs(att[-tail:, :2]).max(axis=0), 1).tolist(),
                "speed_ms": np.round(vel[-1, 1:], 3).tolist(),
            })
    finally:
        env.close()
    tilts = np.array(max_tilts)
    offs = np.abs(np.array(pass_offsets)) if pass_offsets else np.zeros((0, 2))

    def q(a: np.ndarray, p: float) -> list[float]:
        return np.round(np.percentile(a, p, axis=0), 3).tolist() if len(a) else []

    where = dict(Counter(f["where"] for f in failures))
    return {"failures": failures, "summary": {
        "episodes": episodes, "failed": len(failures), "where": where,
        "max_tilt_deg_median": q(tilts, 50), "max_tilt_deg_p95": q(tilts, 95),
        "passed_offset_m_median": q(offs, 50), "passed_offset_m_p95": q(offs, 95),
        "passages_flown": len(offs)}}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policy")
    ap.add_argument("levels")
    ap.add_argument("--drone", choices=body_names())
    ap.add_argument("--wind", type=float, default=0.0, help="legacy push, m/s^2")
    ap.add_argument("--gust", type=float, default=0.0, help="gusts' peak air speed, m/s")
    ap.add_argument("--teacher", action="store_true",
                    help="fly the policy's recorded teacher instead (the same episodes)")
    ap.add_argument("--max-steps", help="N or auto, as passnav eval's")
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    got = fly(args.policy, args.levels, args.episodes, args.drone, args.wind, args.gust,
              args.teacher, args.max_steps)
    for f in got["failures"]:
        print(f"ep {f['episode']:3d} {f['level']}: {f['where']}, wall {f['wall']}/{f['walls']} "
              f"{f['shape']} "
              f"{f['opening']} m, {f['distance_to_wall_m']} m before it "
              f"({f['past_previous_wall_m']} m past the last), shift {f['shift_m']}, "
              f"bearing {f['bearing_deg']} deg, "
              f"off centre {f['off_centre_m']} (margin {f['margin_m']}), tilt "
              f"{f['tilt_deg']} (last 2 s max {f['tail_max_tilt_deg']})")
    print(json.dumps(got["summary"]))
    if args.out is not None:
        meta = {"policy": args.policy, "levels": args.levels, "drone": args.drone,
                "wind": args.wind, "gust_speed": args.gust, "teacher": args.teacher,
                "max_steps": args.max_steps,
                "episodes": args.episodes, "seed": 0, "stochastic": False,
                "command": "python scripts/flight_failures.py "
                + " ".join(sys.argv[1:] if argv is None else argv)}
        atomic_write_bytes(args.out, json.dumps({**meta, **got}, indent=1).encode())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
