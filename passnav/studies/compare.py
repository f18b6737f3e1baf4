"""``passnav compare``: the paper's Table 2 as a sweep of algorithm x stack size x seed.

The config is a :class:`passnav.studies.sweep.SweepConfig` whose ``rows`` are the table rows (e.g.
``{name: SAC, overrides: {algo: sac}}``). After the sweep, :func:`aggregate` gives, per row
and evaluation level set, the Table 2 columns as mean ± std over seeds: average episode
length, reward, success rate, collision rate (deterministic evaluation), final training loss (policy +
value loss of the last logged update) and the success rate of the last training rollout
(the column the paper's Table 2 reports). :func:`plot_curves` draws the rows' mean learning curves (the
paper's Fig. 7) from the runs' ``metrics.csv``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from passnav.core.files import atomic_write_bytes, write_table
from passnav.rl.run_folder import RunFolder

COLUMNS = ("length", "reward", "success_rate", "collision_rate", "final_loss", "rollout_success")


def _loss(r: dict[str, Any]) -> float:
    parts = [r.get("final_policy_loss"), r.get("final_value_loss")]
    vals = [float(p) for p in parts if p is not None and not math.isnan(float(p))]
    return float(sum(vals)) if vals else math.nan


def _rollout_success(r: dict[str, Any]) -> float:
    """Success rate of the last logged training rollout (the paper's Table 2 column)."""
    value = r.get("final_rollout_success")
    metrics = RunFolder(Path(r.get("out", ""))).metrics
    if value is None and metrics.exists():
        from passnav.training.curves import read_metrics

        rows = read_metrics(metrics)
        value = rows[-1]["success_rate"] if rows else None
    return math.nan if value is None else float(value)


def aggregate(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (table row, level set): mean and std over seeds of :data:`COLUMNS`."""
    groups: dict[tuple[str, str], list[dict[str, float]]] = {}
    failed: dict[str, int] = {}
    for r in results:
        if r["status"] != "ok":
            failed[r["row"]] = failed.get(r["row"], 0) + 1
            continue
        for levels, ev in r["eval"].items():
            groups.setdefault((r["row"], levels), []).append(
                {**ev, "final_loss": _loss(r), "rollout_success": _rollout_success(r)})
    table = []
    for (row, levels), runs in groups.items():
        entry: dict[str, Any] = {"row": row, "levels": levels, "seeds": len(runs),
                                 "failed_runs": failed.get(row, 0)}
        for col in COLUMNS:
            vals = np.array([x[col] for x in runs], float)
            entry[col] = {"mean": float(np.nanmean(vals)) if np.isfinite(vals).any() else math.nan,
                          "std": float(np.nanstd(vals)) if np.isfinite(vals).any() else math.nan}
        table.append(entry)
    return table


def write_compare(table: list[dict[str, Any]], out: str | Path) -> list[Path]:
    """``out.json``, ``out.csv`` and a markdown ``out.md`` of :func:`aggregate`'s table."""
    csv_rows = [{"row": e["row"], "levels": e["levels"], "seeds": e["seeds"],
                 **{f"{c}_{s}": e[c][s] for c in COLUMNS for s in ("mean", "std")}}
                for e in table]
    lines = ["| row | levels | seeds | length | reward | success | collision | final loss "
             "| final rollout success |", "|---|---|---|---|---|---|---|---|---|"]
    for e in table:
        cells = [f"{e[c]['mean']:.3g} ± {e[c]['std']:.2g}" for c in COLUMNS]
        lines.append(f"| {e['row']} | {e['levels']} | {e['seeds']} | " + " | ".join(cells) + " |")
    return write_table(out, table, csv_rows, "\n".join(lines))


def plot_curves(results: list[dict[str, Any]], out_png: str | Path) -> Path:
    """Mean (over seeds) rollout success and episode reward vs steps, one line per row
    (:func:`passnav.core.figures.mean_curves_png`)."""
    from passnav.core.figures import mean_curves_png
    from passnav.training.curves import read_metrics

    rows: dict[str, list[list[dict[str, float]]]] = {}
    for r in results:
        metrics = RunFolder(Path(r.get("out", ""))).metrics
        if r["status"] == "ok" and metrics.exists():
            rows.setdefault(r["row"], []).append(read_metrics(metrics))
    atomic_write_bytes(Path(out_png), mean_curves_png(rows))
    return Path(out_png)
