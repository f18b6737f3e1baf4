"""Where a pilot fails, corridor by corridor: its success on each corridor of a level set and
the wall each failed episode ended at (``passnav analyze corridors``; it was
``scripts/per_level_failures.py``).

It flies the episodes of ``passnav eval`` (deterministic, episode k reset with seed k and its
corridor drawn as eval draws it, the policy's training env with ``drone`` / ``wind`` /
``gust`` / ``max_steps`` on top) through :func:`passnav.evaluation.evaluate.evaluate`, and
groups them by corridor: episodes, success rate, ``failed_at_wall`` (``{"k": count}``: k the
1-based wall the failed episodes ended at, a collision or the step limit), and per wall after
the first its passage's largest |shift| (lateral or vertical, m) from the previous passage and
its passage-to-passage bearing (deg, :meth:`passnav.levels.model.Level.bearings`).

:func:`plot` draws F.png beside the command's F.json (the rows and the command) and F.csv (a
row per corridor): success per corridor, worst first, and the failures per wall.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from passnav.core.figures import figure_png
from passnav.evaluation.evaluate import EvalRequest, env_overrides, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.levels.model import discover_levels, load_level


def per_corridor(policy: str, levels: str, episodes: int = 200, workers: int = 1,
                 drone: str | None = None, wind: float = 0.0, gust: float = 0.0,
                 max_steps: str | None = None,
                 progress: Callable[[int], None] | None = None) -> list[dict[str, Any]]:
    """One row per corridor of ``levels`` that an episode flew (sorted by name)."""
    env = env_overrides(wind=wind, gust=gust, drone=drone, max_steps=max_steps)
    summary, _ = evaluate(EvalRequest(PolicySpec(checkpoint=policy), levels, sets=1,
                                      episodes=episodes, seed=0, workers=workers, env=env),
                          progress=progress)
    dirs = {d.name: d for d in discover_levels(levels)}
    rows = []
    for name, stats in summary["per_level"].items():
        level = load_level(dirs[name], check_files=False)
        walls = level.walls
        shifts = [round(max(abs(b.passage.y - a.passage.y), abs(b.passage.z - a.passage.z)), 2)
                  for a, b in zip(walls, walls[1:])]
        rows.append({"level": name, "walls": len(walls), "episodes": stats["episodes"],
                     "success": stats["success"],
                     "failed_at_wall": {str(int(k) + 1): n for k, n in
                                        stats["failed_after_passages"].items()},
                     "shapes": [w.passage.shape for w in walls],
                     "max_shift_from_previous_m": shifts,
                     "bearing_deg": [round(b, 1) for b in level.bearings()]})
    return rows


def plot(rows: list[dict[str, Any]], title: str) -> bytes:
    """Two panels: success per corridor, worst first (a bar each); and the failed episodes
    per wall (1-based), summed over the corridors. PNG bytes."""
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9.6, 3.6))
    ranked = sorted(rows, key=lambda r: (r["success"], r["level"]))
    ax1.bar(range(len(ranked)), [r["success"] for r in ranked], width=1.0)
    ax1.set_xlabel("corridor, worst first")
    ax1.set_ylabel("success")
    ax1.set_ylim(0, 1.02)
    failed = sum(n for r in rows for n in r["failed_at_wall"].values())
    episodes = sum(r["episodes"] for r in rows)
    ax1.set_title(f"{len(rows)} corridors, {failed} of {episodes} episodes failed", fontsize=9)
    most = max((len(r["shapes"]) for r in rows), default=1)
    per_wall = np.zeros(most)
    for r in rows:
        for k, n in r["failed_at_wall"].items():
            per_wall[int(k) - 1] += n
    ax2.bar(range(1, most + 1), per_wall)
    ax2.set_xlabel("wall (1-based)")
    ax2.set_ylabel("failed episodes")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return figure_png(fig, dpi=110)
