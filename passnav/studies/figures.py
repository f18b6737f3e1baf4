"""A study table's figures: every run's success per test against the bars
(:func:`figure`), and the runs' training curves (:func:`curves`); PNG bytes."""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Any

from passnav.rl.run_record import RunRecord
from passnav.studies.schema import ReportSpec


def several_rows(table: list[dict]) -> bool:
    return len({r.get("name", "") for r in table}) > 1


def row_label(r: dict, multi: bool) -> str:
    if r["seed"] is None:
        return r["name"]
    return f"{r['name']} s{r['seed']}" if multi else f"seed {r['seed']}"


def _row_colour(k: int, rows: int) -> Any:
    """The colour of row ``k`` of ``rows`` (a report of many rows: tab20's twenty)."""
    import matplotlib.pyplot as plt

    return plt.get_cmap("tab20")(k % 20) if rows > 10 else f"C{k}"


def figure(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> bytes:
    """Every run's success per test (one dot per run) and each test's bar."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    multi = several_rows(table)
    tests = [t for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    by_row = bool(spec.sources)  # many runs: a colour per row, its seeds side by side
    names = list(dict.fromkeys(r["name"] for r in table))
    fig, ax = plt.subplots(figsize=(11, 4.2) if by_row else (8, 3.6))
    labelled: set[str] = set()
    for j, t in enumerate(tests):
        for i, r in enumerate(table):
            if f"{t.name}_success" not in r:
                continue
            if by_row:
                k = names.index(r["name"])
                x = j + (k - (len(names) - 1) / 2) * 0.7 / max(len(names), 1)
                label = None if r["name"] in labelled else r["name"]
                labelled.add(r["name"])
                ax.plot(x, r[f"{t.name}_success"], "o", ms=4, alpha=0.8, label=label,
                        color=_row_colour(k, len(names)))
            else:
                ax.plot(j + (i - (len(table) - 1) / 2) * 0.12, r[f"{t.name}_success"], "o",
                        color=f"C{i}", label=row_label(r, multi) if j == 0 else None)
        if t.bar is not None:
            ax.hlines(t.bar, j - 0.35, j + 0.35, color="k", ls="--", lw=1,
                      label="bar (min over seeds)" if j == 0 else None)
        for m, ref in zip("D^vs", spec.references, strict=False):
            if t.name in ref.values:
                ax.plot(j + 0.42, ref.values[t.name], m, color="k", ms=5,
                        label=ref.row if ref.row not in labelled else None)
                labelled.add(ref.row)
    ax.set_xticks(range(len(tests)))
    ax.set_xticklabels([t.label or t.name for t in tests], fontsize=8)
    ax.set_ylabel("deterministic success")
    low = min((r[f"{t.name}_success"] for t in tests for r in table if f"{t.name}_success" in r),
              default=1.0)
    ax.set_ylim(min(0.5, low - 0.05), 1.01)
    against = "against the issue's bars" if any(t.bar is not None for t in tests) else "per test"
    ax.set_title(f"{spec.title}, every {'run' if multi else 'seed'} {against}")
    if by_row:
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    else:
        ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return figure_png(fig)


def curves(spec: ReportSpec, data: Path, table: list[dict]) -> bytes:
    """Per run: rollout success, the periodic evaluation, and the ``over_training`` test."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    over_training = spec.over_training is not None
    panels = 2 + over_training + spec.training
    fig, axes = plt.subplots(1, panels, figsize=(4 * panels, 3.4), sharex=not spec.training)
    axes = list(axes)
    by_minutes = axes.pop() if spec.training else None
    names = list(dict.fromkeys(r["name"] for r in table))
    labelled: set[str] = set()
    for i, r in enumerate(table):
        folder = f"{r['name']}_s{r['seed']}" if r["name"] else f"s{r['seed']}"
        m = RunRecord.read(Path(r["folder"]) if "folder" in r else data / folder).metrics
        if not m:
            continue
        steps = [float(x["global_step"]) for x in m]
        roll = [float(x["success_rate"] or "nan") for x in m]
        who = row_label(r, several_rows(table))
        c = f"C{i}"
        if spec.sources:  # many runs: a colour per row, one legend entry
            k, who = names.index(r["name"]), (None if r["name"] in labelled else r["name"])
            c = _row_colour(k, len(names))
            labelled.add(r["name"])
        axes[0].plot(steps, roll, color=c, lw=1, label=who)
        if by_minutes is not None and "steps_per_s" in m[0]:
            # the logged throughput's integral: sum(steps between rows / steps_per_s), so the
            # periodic evaluations are left out
            minutes = list(itertools.accumulate(
                (b - a) / float(x["steps_per_s"]) / 60
                for a, b, x in zip([0.0, *steps], steps, m, strict=False)))
            by_minutes.plot(minutes, roll, color=c, lw=1)
        key = "val_success_rate" if "val_success_rate" in m[0] else "eval_success_rate"
        ev = [(float(x["global_step"]), float(x[key])) for x in m
              if x.get(key) and x[key] != "nan"]
        if ev:
            axes[1].plot(*zip(*ev), "o-", color=c, lw=1, ms=3, label=who)
        over = r.get(f"{spec.over_training}_over_training")
        if over:
            axes[2].plot(*zip(*over), "s-", color=c, lw=1, ms=4, label=who)
    axes[0].set_title("rollout success (training levels)", fontsize=9)
    if over_training:
        axes[2].set_title(spec.over_training_title, fontsize=9)
    axes[1].set_title(spec.eval_title, fontsize=9)
    for ax in axes:
        ax.set_xlabel("env steps")
        ax.set_ylim(0, 1.02)
        if ax.get_legend_handles_labels()[0] and not spec.sources:
            ax.legend(fontsize=8)
    if by_minutes is not None:
        by_minutes.set_title("rollout success against training minutes", fontsize=9)
        by_minutes.set_xlabel("minutes (logged throughput)")
        by_minutes.set_ylim(0, 1.02)
    if spec.sources:  # one legend of the rows, beside the panels
        fig.legend(*axes[0].get_legend_handles_labels(), fontsize=7, loc="center right")
        fig.tight_layout(rect=(0, 0, 0.8, 1))
    else:
        fig.tight_layout()
    return figure_png(fig)
