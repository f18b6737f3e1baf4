"""PNG output shared by every figure (matplotlib, Agg backend): same figure, same bytes; and
the generic drawings of training logs (:func:`mean_curves_png`)."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

#: Fixed PNG metadata so that the same figure gives the same bytes.
PNG_METADATA = {"Software": "passnav"}


def figure_png(fig, dpi: int = 100) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata=PNG_METADATA)
    plt.close(fig)
    return buf.getvalue()


def mean_curves_png(groups: dict[str, list[list[dict]]]) -> bytes:
    """Per group (``{label: [one metrics.csv's rows per seed]}``, rows with ``global_step``,
    ``success_rate`` and ``ep_reward_mean``): the mean over its seeds of rollout success and
    episode reward against env steps, on the shortest seed's steps; two panels, a line per
    group."""
    import numpy as np
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 4), layout="constrained")
    axes = fig.subplots(1, 2)
    for label, runs in groups.items():
        n = min(len(m) for m in runs)
        if n == 0:
            continue
        steps = [runs[0][i]["global_step"] for i in range(n)]
        for ax, key in zip(axes, ("success_rate", "ep_reward_mean"), strict=True):
            vals = np.array([[m[i][key] for i in range(n)] for m in runs], float)
            ax.plot(steps, np.nanmean(vals, axis=0) if np.isfinite(vals).any() else vals[0],
                    label=f"{label} ({len(runs)} seeds)")
    for ax, title in zip(axes, ("rollout success rate", "episode reward"), strict=True):
        ax.set_title(title)
        ax.set_xlabel("env steps")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)  # (no fixed metadata: the committed bytes' way)
    return buf.getvalue()
