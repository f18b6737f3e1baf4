"""How much of a teacher's label the camera's geometry cannot tell: the scripted teacher's
actions predicted from what a frame stack shows of the next passage, on fresh corridors
against the corridors the predictor was fitted on (issue 38's diagnosis).

    .venv/bin/python scripts/label_ambiguity.py TRAIN_LEVELS FRESH_LEVELS \\
        [--teacher KEY=VALUE ...] [--law NAME:KEY=VALUE,...] [--out F.json]

The teacher of ``experiments/wide/blend.yaml`` (closing time 1.5 s, blend look-ahead 1 m)
flies every corridor of both sets blind and calm (episode k: corridor k, seed k; TRAIN twice,
with seeds k and k + 10000). At every state each law labels it (the teacher's law, and the laws
given with ``--law``, e.g. ``angle2:angle_gain=2``). The **visible features** of a state are
what the last three frames show of the next passage: its bearing (tan of the lateral and
vertical angle from the camera axis to its centre, from the drone to its entry face) and its
angular size (passage size over that distance), now and one and two actions earlier (the
stack's motion). A k-nearest-neighbour regressor (k = 10, standardised features) fitted on
TRAIN's first flights predicts each label on

- ``own``: TRAIN's second flights (the same corridors, other starts and gusts): what a
  student that memorised its corridors could reach;
- ``fresh``: FRESH: what the geometry alone tells.

The RMSE (of both action components together) against the label's own RMS is the share the
camera's geometry cannot tell. A law whose labels follow the bearing should leave less.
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
from passnav.teachers.config import TeacherConfig
from passnav.teachers.scripted import ScriptedTeacher

BASE = {"closing_time": 1.5, "lookahead": "blend", "blend_distance": 1.0}
K = 10


def visible(u) -> np.ndarray:
    """(3,): tan of the lateral and vertical bearings to the next passage's centre and its
    angular size, from the drone's centre to the wall's entry face."""
    walls = u.level.walls
    w = walls[min(u.passages_passed, len(walls) - 1)]
    p = u.drone_position
    d = max(w.x - w.thickness / 2 - p[0], 0.05)
    return np.array([(w.passage.y - p[1]) / d, (w.passage.z - p[2]) / d, w.passage.size / d])


def fly(levels: str, laws: dict[str, ScriptedTeacher], seeds: list[int]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Features (N, 9) and each law's labels (N, 2) of every state the first law flies."""
    dirs = discover_levels(levels)
    env = PassageNavEnv(level=[str(d) for d in dirs], config={"max_steps": None})
    u = env.unwrapped
    u.blind = True
    pilot = next(iter(laws.values()))
    feats, labels = [], {n: [] for n in laws}
    for offset in seeds:
        for k in range(len(dirs)):
            env.reset(seed=k + offset, options={"level": k})
            hist = [visible(u)] * 3
            while True:
                hist = hist[1:] + [visible(u)]
                feats.append(np.concatenate(hist[::-1]))
                for n, t in laws.items():
                    labels[n].append(t(env))
                _, _, term, trunc, _ = env.step(pilot(env))
                if term or trunc:
                    break
    env.close()
    return np.array(feats), {n: np.array(v) for n, v in labels.items()}


def knn_predict(x_fit: np.ndarray, y_fit: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Mean label of the K nearest fitted states (standardised features), (N, 2)."""
    mu, sd = x_fit.mean(0), x_fit.std(0) + 1e-9
    a = torch.as_tensor((x_fit - mu) / sd, dtype=torch.float32)
    out = []
    for start in range(0, len(x), 2048):
        b = torch.as_tensor((x[start:start + 2048] - mu) / sd, dtype=torch.float32)
        idx = torch.cdist(b, a).topk(K, largest=False).indices.numpy()
        out.append(y_fit[idx].mean(1))
    return np.concatenate(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("train_levels")
    ap.add_argument("fresh_levels")
    ap.add_argument("--law", action="append", default=[], metavar="NAME:KEY=VALUE,...",
                    help="another labelling law: the base teacher with these settings")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    laws = {"blend": ScriptedTeacher(TeacherConfig(**BASE))}
    for item in args.law:
        name, _, kv = item.partition(":")
        settings = dict(BASE)
        for pair in filter(None, kv.split(",")):
            key, _, value = pair.partition("=")
            settings[key] = float(value) if key != "lookahead" else value
        laws[name] = ScriptedTeacher(TeacherConfig(**settings))
    x_fit, y_fit = fly(args.train_levels, laws, [0])
    x_own, y_own = fly(args.train_levels, laws, [10000])
    x_new, y_new = fly(args.fresh_levels, laws, [0])
    rows = {}
    for name in laws:
        row = {}
        for split, x, y in (("own", x_own, y_own), ("fresh", x_new, y_new)):
            pred = knn_predict(x_fit, y_fit[name], x)
            err = float(np.sqrt(((pred - y[name]) ** 2).sum(1).mean()))
            rms = float(np.sqrt((y[name] ** 2).sum(1).mean()))
            row[split] = {"rmse": round(err, 4), "label_rms": round(rms, 4),
                          "unexplained": round(err / rms, 4)}
        rows[name] = row
        print(f"{name:>10}: own {row['own']['rmse']:.4f} ({row['own']['unexplained']:.3f} of "
              f"the label), fresh {row['fresh']['rmse']:.4f} "
              f"({row['fresh']['unexplained']:.3f})")
    if args.out is not None:
        meta = {"train_levels": args.train_levels, "fresh_levels": args.fresh_levels,
                "states": {"fit": len(x_fit), "own": len(x_own), "fresh": len(x_new)},
                "k": K, "laws": {n: t.config.model_dump() for n, t in laws.items()},
                "command": "python scripts/label_ambiguity.py "
                + " ".join(sys.argv[1:] if argv is None else argv)}
        atomic_write_bytes(args.out, json.dumps({**meta, "results": rows}, indent=1).encode())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
