"""A pilot's failure rate per passage transition, by the bearing to the passage it must steer
for: fresh corridors against its own training corridors (issue 38's measure of the
train/fresh gap).

    .venv/bin/python scripts/bearing_failures.py POLICY --set fresh=levels/heldout_wide \\
        --set own=RUN/levels/train [--episodes-per-corridor 1] [--out DIR/NAME]

Each set's corridors are flown in order, corridor k (sorted by name) in episode k with reset
seed k, deterministic, calm, with the corridor's own step limit (``--max-steps auto``), in the
policy's training env. A **transition** is the flight from the exit of one slab (the start,
for the first wall) through the next wall's passage; it is *flown* if the drone reached that
exit, and *failed* if the episode ended before it passed the wall (a collision or the step
limit). Its **bearing** is read at that exit, from the drone's position: the angle between the
camera axis (+x, the flight direction) and the line to the next passage's centre,
``atan(hypot(dy, dz) / dx)``; with the 90-degree camera a passage is in the frame up to about
45 degrees (lateral or vertical). The lateral and vertical bearings are kept in the JSON too.

Writes NAME.json (the table and the command), NAME.csv and NAME.md (the table: per set and
bearing bin, transitions flown, failed, failure rate), NAME.png (the rates, set beside set)
and NAME_transitions.csv (every transition: set, episode, level, wall, ..., failed).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from passnav.core.figures import figure_png
from passnav.core.files import atomic_write_bytes, table_csv, write_table
from passnav.evaluation.evaluate import check_policy_matches, env_overrides
from passnav.evaluation.policies import PolicySpec, load_actor
from passnav.levels.model import discover_levels

#: Bearing bins (degrees, [low, high)); the last is open.
BINS = (0.0, 15.0, 25.0, 35.0, 45.0, math.inf)


def bin_label(low: float, high: float) -> str:
    return f"{low:g}-{high:g}" if math.isfinite(high) else f">={low:g}"


def transitions(positions: np.ndarray, walls, passed: int) -> list[dict]:
    """The transitions of one episode: ``positions`` (T, 3) the drone's centre at reset and
    after every action, ``walls`` the corridor's walls, ``passed`` the passages it passed.
    One dict per transition flown: wall index (1-based), the passage's opening (m), the
distance from the reference point to the wall's entry face (m), bearings (deg), failed."""
    out = []
    for i, w in enumerate(walls):
        if i > passed:
            break  # never reached this wall's previous exit
        if i == 0:
            ref = positions[0]
        else:
            exit_x = walls[i - 1].x + walls[i - 1].thickness / 2
            beyond = np.nonzero(positions[:, 0] >= exit_x)[0]
            if not len(beyond):
                break  # failed inside the previous slab: its own transition counts it
            ref = positions[beyond[0]]
        dx = max(w.x - w.thickness / 2 - ref[0], 1e-6)  # to the entry face
        dy, dz = w.passage.y - ref[1], w.passage.z - ref[2]
        out.append({"wall": i + 1, "walls": len(walls),
                    "opening_m": round(w.passage.opening(w.thickness), 3),
                    "from_exit_m": round(float(dx), 3),
                    "bearing_deg": round(math.degrees(math.atan2(math.hypot(dy, dz), dx)), 2),
                    "lateral_deg": round(math.degrees(math.atan2(dy, dx)), 2),
                    "vertical_deg": round(math.degrees(math.atan2(dz, dx)), 2),
                    "failed": i == passed})
    return out


def fly_set(policy: str, levels: str, per_corridor: int) -> list[dict]:
    """Every transition flown on the corridors of ``levels`` (see the module docstring)."""
    from passnav.envs.passage_nav import PassageNavEnv

    env_kwargs = check_policy_matches(policy, env_overrides(max_steps="auto"))
    dirs = discover_levels(levels)
    env = PassageNavEnv(level=[str(d) for d in dirs], **env_kwargs)
    act = load_actor(PolicySpec(checkpoint=policy))
    rows = []
    try:
        for k in range(len(dirs) * per_corridor):
            obs, info = env.reset(seed=k, options={"level": k % len(dirs)})
            walls = env.level.walls
            track = [info["position"]]
            while True:
                obs, _, term, trunc, info = env.step(act(obs, None))
                track.append(info["position"])
                if term or trunc:
                    break
            passed = len(walls) if info["is_success"] else int(info["passages_passed"])
            for t in transitions(np.asarray(track, float), walls, passed):
                rows.append({"episode": k, "level": info["level"], **t})
    finally:
        env.close()
    return rows


def table(by_set: dict[str, list[dict]]) -> list[dict]:
    """Per set and bearing bin: transitions flown, failed, failure rate."""
    out = []
    for name, rows in by_set.items():
        b = np.array([r["bearing_deg"] for r in rows])
        f = np.array([r["failed"] for r in rows], bool)
        for low, high in zip(BINS[:-1], BINS[1:], strict=True):
            inside = (b >= low) & (b < high)
            n = int(inside.sum())
            out.append({"set": name, "bearing_deg": bin_label(low, high), "flown": n,
                        "failed": int(f[inside].sum()),
                        "failure_rate": round(float(f[inside].mean()), 4) if n else None})
    return out


def plot(rows: list[dict], title: str) -> bytes:
    """The failure rate per bearing bin, one bar per set; PNG bytes."""
    import matplotlib.pyplot as plt

    labels = [bin_label(lo, hi) for lo, hi in zip(BINS[:-1], BINS[1:], strict=True)]
    sets = list(dict.fromkeys(r["set"] for r in rows))
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    width = 0.8 / len(sets)
    for j, name in enumerate(sets):
        rates = [next((r["failure_rate"] for r in rows if r["set"] == name
                       and r["bearing_deg"] == lab), None) for lab in labels]
        xs = [i + (j - (len(sets) - 1) / 2) * width for i in range(len(labels))]
        ax.bar(xs, [np.nan if v is None else v for v in rates], width, label=name)
    ax.set_xticks(range(len(labels)), [f"{lab} deg" for lab in labels])
    ax.set_xlabel("bearing to the next passage at the previous slab's exit")
    ax.set_ylabel("failure rate per transition")
    ax.set_title(title, fontsize=9)
    ax.legend()
    fig.tight_layout()
    return figure_png(fig, dpi=110)


def markdown(rows: list[dict]) -> str:
    """The table as markdown: a row per set, a column per bearing bin (failed / flown)."""
    labels = list(dict.fromkeys(r["bearing_deg"] for r in rows))
    lines = ["| set | " + " | ".join(f"{lab} deg" for lab in labels) + " |",
             "|---" * (len(labels) + 1) + "|"]
    for name in dict.fromkeys(r["set"] for r in rows):
        cells = []
        for lab in labels:
            r = next(r for r in rows if r["set"] == name and r["bearing_deg"] == lab)
            rate = "–" if r["failure_rate"] is None else f"{r['failure_rate']:.3f}"
            cells.append(f"{rate} ({r['failed']}/{r['flown']})")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write(out: Path, meta: dict, by_set: dict[str, list[dict]], title: str) -> None:
    """NAME.{json,csv,md,png} (the table) and NAME_transitions.csv (every transition)."""
    rows = table(by_set)
    write_table(out, {**meta, "table": rows}, rows, markdown(rows),
                {f"{out.name}.png": plot(rows, title)})
    flat = [{"set": name, **t} for name, ts in by_set.items() for t in ts]
    atomic_write_bytes(out.with_name(f"{out.name}_transitions.csv"), table_csv(flat))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policy", help="a checkpoint or policy file")
    ap.add_argument("--set", action="append", required=True, metavar="NAME=LEVELS",
                    help="a named level set (give two or more: fresh=..., own=...)")
    ap.add_argument("--episodes-per-corridor", type=int, default=1)
    ap.add_argument("--out", type=Path, help="DIR/NAME: writes NAME.{json,csv,png}")
    args = ap.parse_args(argv)
    sets = {}
    for item in args.set:
        name, sep, levels = item.partition("=")
        if not sep or not name or not levels:
            ap.error(f"--set {item!r}: expected NAME=LEVELS")
        sets[name] = levels
    by_set = {name: fly_set(args.policy, levels, args.episodes_per_corridor)
              for name, levels in sets.items()}
    rows = table(by_set)
    for r in rows:
        print(f"{r['set']:>8} {r['bearing_deg']:>6} deg: {r['failed']:4d} / {r['flown']:5d}"
              f" failed ({r['failure_rate']})")
    if args.out is not None:
        meta = {"policy": args.policy, "sets": sets,
                "episodes_per_corridor": args.episodes_per_corridor, "max_steps": "auto",
                "stochastic": False, "command": "python scripts/bearing_failures.py "
                + " ".join(sys.argv[1:] if argv is None else argv)}
        title = f"{Path(args.policy).parent.parent.name}: failures per transition, by bearing"
        write(args.out, meta, by_set, title)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
