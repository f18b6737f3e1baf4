"""Evaluation figures: action distributions and success under image noise (Figs. 12-14).

Every function returns PNG bytes; none opens a window.
"""

from __future__ import annotations

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from passnav.core.figures import figure_png  # noqa: E402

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
