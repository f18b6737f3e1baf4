"""A pilot's failure rate per passage transition, by the bearing to the passage it must steer
for: fresh corridors against its own training corridors (issue 38's measure of the
train/fresh gap; ``passnav analyze bearings``).

Each set's corridors are flown in order, corridor k (sorted by name) in episode k with reset
seed k, deterministic, calm, with the corridor's own step limit (``--max-steps auto``), in the
policy's training env. A **transition** is the flight from the exit of one slab (the start,
for the first wall) through the next wall's passage; it is *flown* if the drone reached that
exit, and *failed* if the episode ended before it passed the wall (a collision or the step
limit). Its **bearing** is read at that exit, from the drone's position: the angle between the
camera axis (+x, the flight direction) and the line to the next passage's centre,
``atan(hypot(dy, dz) / dx)``; with the 90-degree camera a passage is in the frame up to about
45 degrees (lateral or vertical). The lateral and vertical bearings are kept in the JSON too.

:func:`write` writes NAME.json (the table and the command), NAME.csv and NAME.md (the table:
per set and bearing bin, transitions flown, failed, failure rate), NAME.png (the rates, set
beside set) and NAME_transitions.csv (every transition: set, episode, level, wall, ...,
failed).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from passnav.analysis.track import InfoTrack
from passnav.core.figures import figure_png
from passnav.core.files import atomic_write_bytes, table_csv, write_table
from passnav.envs.rollout import Start, fly_episodes
from passnav.evaluation.evaluate import check_policy_matches, env_overrides
from passnav.evaluation.policies import PolicySpec, load_actor
from passnav.levels.model import bearing_from, discover_levels, transition_starts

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
    for i, start in enumerate(transition_starts(positions[:, 0], walls)):
        if i > passed:
            break  # never reached this wall's previous exit
        w = walls[i]
        dx, bearing, lateral, vertical = bearing_from(positions[start], w)
        out.append({"wall": i + 1, "walls": len(walls),
                    "opening_m": round(w.passage.opening(w.thickness), 3),
                    "from_exit_m": round(float(dx), 3),
                    "bearing_deg": round(bearing, 2),
                    "lateral_deg": round(lateral, 2),
                    "vertical_deg": round(vertical, 2),
                    "failed": i == passed})
    return out


def fly_set(policy: str, levels: str, per_corridor: int = 1,
            progress: Callable[[int], None] | None = None) -> list[dict]:
    """Every transition flown on the corridors of ``levels`` (see the module docstring),
    ``per_corridor`` episodes a corridor; ``progress(1)`` after each episode."""
    from passnav.envs.passage_nav import PassageNavEnv

    env_kwargs = check_policy_matches(policy, env_overrides(max_steps="auto"))
    dirs = discover_levels(levels)
    env = PassageNavEnv(level=[str(d) for d in dirs], **env_kwargs)
    rows = []
    try:
        act = load_actor(PolicySpec(checkpoint=policy))
        for k in range(len(dirs) * per_corridor):
            track = InfoTrack()
            start = Start(k, seed=k, options={"level": k % len(dirs)})
            (episode,) = fly_episodes(act, env, [start], hooks=[track])
            walls = env.level.walls
            passed = len(walls) if episode.success else episode.passages
            for t in transitions(np.asarray(track.array("position"), float), walls, passed):
                rows.append({"episode": k, "level": episode.level, **t})
            if progress is not None:
                progress(1)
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


def write(out: Path, meta: dict, by_set: dict[str, list[dict]], title: str) -> list[Path]:
    """NAME.{json,csv,md,png} (the table) and NAME_transitions.csv (every transition); the
    paths written, in that order."""
    rows = table(by_set)
    paths = write_table(out, {**meta, "table": rows}, rows, markdown(rows),
                        {f"{out.name}.png": plot(rows, title)})
    flat = [{"set": name, **t} for name, ts in by_set.items() for t in ts]
    paths.append(out.with_name(f"{out.name}_transitions.csv"))
    atomic_write_bytes(paths[-1], table_csv(flat))
    return paths
