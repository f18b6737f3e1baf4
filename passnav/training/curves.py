"""A run's metrics.csv and its training curves (the paper's Fig. 7)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")


def read_metrics(path: str | Path) -> list[dict[str, float]]:
    """metrics.csv rows as floats (empty cells -> NaN)."""
    with Path(path).open(newline="") as f:
        return [
            {
                key: float(value) if value not in ("", None) else math.nan
                for key, value in row.items()
            }
            for row in csv.DictReader(f)
        ]


def plot_training_curves(metrics_csv: str | Path, out_png: str | Path) -> Path:
    """Episode reward, length, success and collision rate vs steps (the paper's Fig. 7)."""
    from matplotlib.figure import Figure

    rows = read_metrics(metrics_csv)
    steps = [row["global_step"] for row in rows]
    fig = Figure(figsize=(10, 7), layout="constrained")
    panels = (
        ("ep_reward_mean", "episode reward"),
        ("ep_length_mean", "episode length"),
        ("success_rate", "success rate"),
        ("collision_rate", "collision rate"),
    )
    for ax, (key, title) in zip(fig.subplots(2, 2).flat, panels, strict=True):
        ax.plot(steps, [row[key] for row in rows], label="rollout")
        eval_key = {
            "success_rate": "eval_success_rate",
            "collision_rate": "eval_collision_rate",
        }.get(key)
        if eval_key and any(not math.isnan(row[eval_key]) for row in rows):
            points = [
                (s, row[eval_key])
                for s, row in zip(steps, rows, strict=True)
                if not math.isnan(row[eval_key])
            ]
            ax.plot(*zip(*points, strict=True), "o--", label="eval (deterministic)")
            ax.legend()
        ax.set(title=title, xlabel="steps")
        ax.grid(alpha=0.3)
    fig.savefig(out_png, dpi=100)
    return Path(out_png)
