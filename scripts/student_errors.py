"""Where a DAgger student's action departs from its teacher's: the error by flight phase, on
its own training corridors against fresh ones (issue 38's diagnosis).

    .venv/bin/python scripts/student_errors.py RUN FRESH_LEVELS [--episodes 120] [--out F.json]

The student (``RUN/checkpoints/final.pt``, deterministic) flies ``--episodes`` episodes of
``RUN/levels/train`` and of FRESH_LEVELS (episode k: corridor k mod n, reset seed k, calm, the
corridor's own step limit), and at every state its action is compared with the label its
teacher (``RUN``'s ``dagger.teacher``) gives there. Each state falls in one phase:

- ``approach``: more than 1.5 m before the next wall's entry face (or past the last wall);
- ``near``: within 1.5 m of it;
- ``in next slab``: the drone's centre inside the next wall's slab;
- ``passed slab``: within the wall just passed, until its rear (half its length) is clear;
- ``blend``: the next metre after that (where the blend look-ahead slides the target, as a
  function of the distance flown since the slab: not in the camera's view).

Per phase: states, the mean squared error (both action components), its share of the whole
error, the RMS of the lateral error and of the lateral label, and the **gain**: the slope of
the student's lateral action on the teacher's (1: it steers as hard as its teacher; below 1
it under-steers, what a regression to an ambiguous label does).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch

from passnav.core.files import atomic_write_bytes
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.model import discover_levels
from passnav.rl.checkpoint import load_checkpoint, load_policy
from passnav.teachers.scripted import ScriptedTeacher
from passnav.training.config import TrainConfig

PHASES = ("approach", "near", "in next slab", "passed slab", "blend")
NEAR_M = 1.5
BLEND_M = 1.0


def phase(u) -> str:
    """The flight phase of the env's current state (see the module docstring)."""
    walls, p, j = u.level.walls, u.drone_position, u.passages_passed
    reach = u.config.drone.half_extent[0]
    if j:
        clear = walls[j - 1].x + walls[j - 1].thickness / 2 + reach
        if p[0] < clear:
            return "passed slab"
        if p[0] < clear + BLEND_M:
            return "blend"
    if j >= len(walls):
        return "approach"  # past the last wall, on to the exit
    w = walls[j]
    ahead = w.x - w.thickness / 2 - p[0]
    return "in next slab" if ahead < 0 else ("near" if ahead < NEAR_M else "approach")


def fly(run: Path, levels: str | Path, episodes: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """(phase, student action (2,), teacher label (2,)) of every state flown."""
    checkpoint = run / "checkpoints" / "final.pt"
    cfg = TrainConfig.model_validate(load_checkpoint(checkpoint)["config"])
    policy = load_policy(checkpoint)
    teacher = ScriptedTeacher(cfg.dagger.teacher)
    dirs = discover_levels(levels)
    env = PassageNavEnv(level=[str(d) for d in dirs],
                        config={**cfg.env.model_dump(mode="json"), "max_steps": None})
    rows = []
    try:
        for k in range(episodes):
            obs, _ = env.reset(seed=k, options={"level": k % len(dirs)})
            while True:
                label = teacher(env)
                with torch.no_grad():
                    action = policy.act(torch.as_tensor(obs)[None])[0].numpy()
                rows.append((phase(env.unwrapped), action, label))
                obs, _, term, trunc, _ = env.step(action)
                if term or trunc:
                    break
    finally:
        env.close()
    return rows


def summary(rows: list[tuple[str, np.ndarray, np.ndarray]]) -> dict[str, dict]:
    """Per phase: states, share, mse, share of the error, lateral RMS of error and label, gain."""
    total = sum(float(((a - y) ** 2).sum()) for _, a, y in rows)
    out = {}
    for name in PHASES:
        sel = [(a, y) for p, a, y in rows if p == name]
        if not sel:
            continue
        a = np.array([s[0] for s in sel])
        y = np.array([s[1] for s in sel])
        sq = ((a - y) ** 2).sum(1)
        lat_y = y[:, 0]
        gain = float((a[:, 0] * lat_y).sum() / max((lat_y ** 2).sum(), 1e-12))
        out[name] = {"states": len(sel), "share": round(len(sel) / len(rows), 3),
                     "mse": round(float(sq.mean()), 4),
                     "share_of_error": round(float(sq.sum()) / max(total, 1e-12), 3),
                     "lateral_error_rms": round(float(np.sqrt(((a - y)[:, 0] ** 2).mean())), 3),
                     "lateral_label_rms": round(float(np.sqrt((lat_y ** 2).mean())), 3),
                     "gain": round(gain, 3)}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path, help="a DAgger run folder")
    ap.add_argument("fresh", help="fresh corridors (never the run's own)")
    ap.add_argument("--episodes", type=int, default=120)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    result = {}
    for name, levels in (("own", args.run / "levels" / "train"), ("fresh", args.fresh)):
        result[name] = summary(fly(args.run, levels, args.episodes))
        print(name)
        for ph, r in result[name].items():
            print(f"  {ph:>12}: {r['states']:5d} states, mse {r['mse']:.4f} "
                  f"({r['share_of_error']:.2f} of the error), lateral error "
                  f"{r['lateral_error_rms']:.3f} vs label {r['lateral_label_rms']:.3f}, "
                  f"gain {r['gain']:.2f}")
    if args.out is not None:
        meta = {"run": str(args.run), "fresh": args.fresh, "episodes": args.episodes,
                "command": "python scripts/student_errors.py "
                + " ".join(sys.argv[1:] if argv is None else argv)}
        atomic_write_bytes(args.out, json.dumps({**meta, **result}, indent=1).encode())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
