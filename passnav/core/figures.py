"""PNG output shared by every figure (matplotlib, Agg backend): same figure, same bytes; and
the generic drawings of runs' figures (:func:`dots_png`: one dot per run and column, against
bars) and training logs (:func:`training_curves_png`, :func:`mean_curves_png`), from plain
numbers: what they mean is the caller's."""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from typing import Any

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


def group_colour(k: int, groups: int) -> Any:
    """The colour of group ``k`` of ``groups`` (many groups: tab20's twenty)."""
    return plt.get_cmap("tab20")(k % 20) if groups > 10 else f"C{k}"


def dots_png(columns: list[tuple[str, str, float | None]], runs: list[tuple[str, str, dict]],
             references: list[tuple[str, dict[str, float]]], title: str,
             grouped: bool) -> bytes:
    """One dot per run and column, each column's bar, fixed reference figures beside.

    ``columns``: ``(key, tick label, bar or None)``; ``runs``: ``(group, label, {key: y})``
    (a run without a key has no dot there); ``references``: ``(name, {key: y})``, drawn
    right of the dots (up to four markers). ``grouped``: a colour and an x offset per
    group, one legend entry each, the legend beside; else a colour and an offset per run.
    """
    groups = list(dict.fromkeys(g for g, _, _ in runs))
    fig, ax = plt.subplots(figsize=(11, 4.2) if grouped else (8, 3.6))
    labelled: set[str] = set()
    for j, (key, _, bar) in enumerate(columns):
        for i, (group, label, ys) in enumerate(runs):
            if key not in ys:
                continue
            if grouped:
                k = groups.index(group)
                x = j + (k - (len(groups) - 1) / 2) * 0.7 / max(len(groups), 1)
                ax.plot(x, ys[key], "o", ms=4, alpha=0.8,
                        label=None if group in labelled else group,
                        color=group_colour(k, len(groups)))
                labelled.add(group)
            else:
                ax.plot(j + (i - (len(runs) - 1) / 2) * 0.12, ys[key], "o",
                        color=f"C{i}", label=label if j == 0 else None)
        if bar is not None:
            ax.hlines(bar, j - 0.35, j + 0.35, color="k", ls="--", lw=1,
                      label="bar (min over seeds)" if j == 0 else None)
        for m, (name, values) in zip("D^vs", references, strict=False):
            if key in values:
                ax.plot(j + 0.42, values[key], m, color="k", ms=5,
                        label=name if name not in labelled else None)
                labelled.add(name)
    ax.set_xticks(range(len(columns)))
    ax.set_xticklabels([tick for _, tick, _ in columns], fontsize=8)
    ax.set_ylabel("deterministic success")
    low = min((ys[key] for key, _, _ in columns for _, _, ys in runs if key in ys), default=1.0)
    ax.set_ylim(min(0.5, low - 0.05), 1.01)
    ax.set_title(title)
    if grouped:
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    else:
        ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return figure_png(fig)


@dataclass
class RunCurves:
    """One run's curves: ``steps`` (env steps) and ``rollout`` (rollout success) of its
    metrics rows, ``minutes`` the training minutes at those rows (None: not drawn);
    ``evals`` and ``over``: ``(step, success)`` points (the periodic evaluations, a test
    over training). ``label`` None: no legend entry."""

    label: str | None
    colour: Any
    steps: list[float]
    rollout: list[float]
    minutes: list[float] | None = None
    evals: list[tuple[float, float]] = field(default_factory=list)
    over: list[tuple[float, float]] = field(default_factory=list)


def training_curves_png(runs: list[RunCurves], titles: tuple[str, str, str | None],
                        by_minutes: bool, legend_beside: bool) -> bytes:
    """Panels of every run: rollout success, the periodic evaluations, with ``titles[2]``
    the ``over`` points, and with ``by_minutes`` rollout success against minutes; the
    legend in each panel, or ``legend_beside`` one of the first panel's beside them."""
    panels = 2 + (titles[2] is not None) + by_minutes
    fig, axes = plt.subplots(1, panels, figsize=(4 * panels, 3.4), sharex=not by_minutes)
    axes = list(axes)
    minutes_ax = axes.pop() if by_minutes else None
    for run in runs:
        axes[0].plot(run.steps, run.rollout, color=run.colour, lw=1, label=run.label)
        if minutes_ax is not None and run.minutes is not None:
            minutes_ax.plot(run.minutes, run.rollout, color=run.colour, lw=1)
        if run.evals:
            axes[1].plot(*zip(*run.evals), "o-", color=run.colour, lw=1, ms=3, label=run.label)
        if run.over:
            axes[2].plot(*zip(*run.over), "s-", color=run.colour, lw=1, ms=4, label=run.label)
    axes[0].set_title(titles[0], fontsize=9)
    if titles[2] is not None:
        axes[2].set_title(titles[2], fontsize=9)
    axes[1].set_title(titles[1], fontsize=9)
    for ax in axes:
        ax.set_xlabel("env steps")
        ax.set_ylim(0, 1.02)
        if ax.get_legend_handles_labels()[0] and not legend_beside:
            ax.legend(fontsize=8)
    if minutes_ax is not None:
        minutes_ax.set_title("rollout success against training minutes", fontsize=9)
        minutes_ax.set_xlabel("minutes (logged throughput)")
        minutes_ax.set_ylim(0, 1.02)
    if legend_beside:
        fig.legend(*axes[0].get_legend_handles_labels(), fontsize=7, loc="center right")
        fig.tight_layout(rect=(0, 0, 0.8, 1))
    else:
        fig.tight_layout()
    return figure_png(fig)
