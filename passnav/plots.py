"""Figures shared by the generator, training and evaluation (matplotlib, Agg backend).

Every function returns PNG bytes or writes a PNG; none opens a window.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from passnav.level import Level  # noqa: E402

#: Fixed PNG metadata so that the same figure gives the same bytes.
PNG_METADATA = {"Software": "passnav"}


def figure_png(fig, dpi: int = 100) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata=PNG_METADATA)
    plt.close(fig)
    return buf.getvalue()


def level_map_png(level: Level) -> bytes:
    """Top view (x-y) and side view (x-z) of a level with its passage centres, like the
    paper's map figures. Returns PNG bytes."""
    c = level.corridor
    fig, (top, side) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for ax, (lo, hi), axis, label in (
        (top, (-c.width / 2, c.width / 2), "y", "top view: y (m)"),
        (side, (0.0, c.height), "z", "side view: z (m)"),
    ):
        ax.add_patch(Rectangle((0, lo), c.length, hi - lo, fill=False, lw=1.5, ec="0.3"))
        start = level.start.y if axis == "y" else level.start.z
        ax.add_patch(Rectangle((level.start.x - 0.15, start[0]), 0.3, start[1] - start[0],
                               color="tab:green", alpha=0.5, label="start region"))
        ax.axvline(level.exit_x, color="tab:red", ls="--", lw=1.2, label="exit line")
        xs, cs = [level.start.x], [sum(start) / 2]
        for i, w in enumerate(level.walls):
            p = w.passage
            centre = p.y if axis == "y" else p.z
            half = p.size / 2
            shade = str(w.appearance.shade)
            x0 = w.x - w.thickness / 2
            ax.add_patch(Rectangle((x0, lo), w.thickness, centre - half - lo, color=shade))
            ax.add_patch(Rectangle((x0, centre + half), w.thickness, hi - centre - half,
                                   color=shade))
            ax.plot(w.x, centre, "o" if p.shape == "sphere" else "s", color="tab:blue", ms=6,
                    label="passage centre" if i == 0 else None)
            ax.annotate(f"{i + 1}", (w.x, hi), textcoords="offset points", xytext=(0, 3),
                        ha="center", fontsize=8)
            xs.append(w.x)
            cs.append(centre)
        ax.plot(xs, cs, ":", color="tab:blue", lw=1)
        ax.set_ylabel(label)
        ax.set_ylim(lo - 0.3, hi + 0.5)
        ax.set_aspect("equal")
    side.set_xlabel("x along the corridor (m)")
    shapes = "/".join(sorted(level.shapes))
    top.set_title(f"{level.name}: {len(level.walls)} walls, {shapes} passages")
    top.legend(loc="upper right", fontsize=7, ncol=3)
    fig.tight_layout()
    return figure_png(fig)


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


ACTION_NAMES = ("lateral (y)", "vertical (z)")


def action_gaussians_png(actions: dict[float, np.ndarray]) -> bytes:
    """Fitted Gaussians of lateral and vertical actions per noise level (the paper's Fig. 12).

    ``actions`` maps a noise strength to the actions taken, (n, 2) in [-1, 1].
    """
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    x = np.linspace(-1, 1, 400)
    for ax, dim in zip(axes, range(2)):
        for s, a in sorted(actions.items()):
            if len(a) == 0:
                continue
            mu, sd = float(a[:, dim].mean()), max(float(a[:, dim].std()), 1e-3)
            ax.plot(x, np.exp(-0.5 * ((x - mu) / sd) ** 2) / (sd * np.sqrt(2 * np.pi)),
                    label=f"noise {s:.0%}: μ={mu:+.2f}, σ={sd:.2f}")
        ax.set(title=f"{ACTION_NAMES[dim]} action", xlabel="action", ylabel="density")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return figure_png(fig)


def action_histograms_png(actions: dict[float, np.ndarray]) -> bytes:
    """Histograms of the action values per noise level (the paper's Fig. 13)."""
    levels = sorted(actions)
    fig, axes = plt.subplots(2, len(levels), figsize=(3.2 * len(levels), 5.5), squeeze=False)
    for j, s in enumerate(levels):
        for dim in range(2):
            ax = axes[dim][j]
            ax.hist(actions[s][:, dim] if len(actions[s]) else [], bins=40, range=(-1, 1),
                    color="tab:blue" if dim == 0 else "tab:orange")
            ax.set_title(f"noise {s:.0%}: {ACTION_NAMES[dim]}", fontsize=9)
            ax.set_xlabel("action")
    fig.tight_layout()
    return figure_png(fig)


def noise_summary_png(summaries: list[dict]) -> bytes:
    """Success, collision, length and reward against noise with ±std bands (the paper's Fig. 14)."""
    xs = np.array([s["noise"] for s in summaries]) * 100
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
    for ax, key, title in zip(axes, ("success", "collision", "length", "reward"),
                              ("success rate", "collision rate", "avg episode length",
                               "avg episode reward")):
        m = np.array([s[key]["mean"] for s in summaries])
        sd = np.array([s[key]["std"] for s in summaries])
        ax.plot(xs, m, "o-")
        ax.fill_between(xs, m - sd, m + sd, alpha=0.25)
        ax.set(title=title, xlabel="noise strength (%)")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return figure_png(fig)
