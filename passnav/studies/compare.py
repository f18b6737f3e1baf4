"""The tables of a sweep's results (its runs' ``result.json``): ``passnav compare``'s and the
seed table of every sweep.

* ``passnav compare``: the paper's Table 2 as a sweep of algorithm x stack size x seed, whose
  ``rows`` are the table rows (e.g. ``{name: SAC, overrides: {algo: sac}}``). :func:`aggregate`
  gives, per row and evaluation level set, the Table 2 columns as mean ± std over seeds:
  average episode length, reward, success rate, collision rate (deterministic evaluation),
  final training loss (policy + value loss of the last logged update) and the success rate of
  the last training rollout (the column the paper's Table 2 reports); :func:`plot_curves`
  draws the rows' mean learning curves (the paper's Fig. 7) from the runs' ``metrics.csv``.
* :func:`seed_table`: every evaluation of every row, per seed, with the mean and the minimum
  over seeds (the minimum is the claim), and the training cost per seed. ``passnav sweep``
  writes it after every finished run as ``OUT/seeds.{json,csv,md}``, read from the runs'
  ``result.json`` alone, so the same command on the committed results rewrites the same bytes.
"""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from passnav.core.files import atomic_write_bytes, write_table
from passnav.storage.run_folder import RunFolder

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


def _evaluations(results: list[dict[str, Any]]) -> list[tuple[dict[str, Any], str, dict]]:
    """``(result, evaluation name, its figures)`` of every evaluation of the finished runs,
    in run order: what both tables group by (row, evaluation)."""
    return [(r, key, ev) for r in results if r.get("status") == "ok"
            for key, ev in r["eval"].items()]


def aggregate(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (table row, level set): mean and std over seeds of :data:`COLUMNS`."""
    groups: dict[tuple[str, str], list[dict[str, float]]] = {}
    failed = Counter(r["row"] for r in results if r["status"] != "ok")
    for r, levels, ev in _evaluations(results):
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


def write_comparison(results: list[dict[str, Any]], out: Path) -> list[Path]:
    """``passnav compare``'s files in ``out``: ``compare.{json,csv,md}`` (:func:`aggregate`,
    :func:`write_compare`) and ``compare_curves.png`` (:func:`plot_curves`)."""
    return [*write_compare(aggregate(results), out / "compare"),
            plot_curves(results, out / "compare_curves.png")]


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


def seed_table(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (study row, evaluation): success per seed, mean, min; collision mean;
    and the training CPU minutes per seed (when the runs recorded them)."""
    groups: dict[tuple[str, str], dict[int, dict[str, Any]]] = {}
    cost: dict[str, dict[int, float]] = {}
    for r, key, ev in _evaluations(results):
        groups.setdefault((r["row"], key), {})[int(r["seed"])] = ev
        if "train_cpu_s" in r:
            cost.setdefault(r["row"], {})[int(r["seed"])] = \
                (r["train_cpu_s"] + r.get("train_sys_s", 0.0)) / 60
    table = []
    for (row, key), by_seed in groups.items():
        seeds = sorted(by_seed)
        success = [by_seed[s]["success_rate"] for s in seeds]
        collision = [by_seed[s]["collision_rate"] for s in seeds]
        table.append({
            "row": row, "evaluation": key, "seeds": seeds,
            "sets": by_seed[seeds[0]].get("sets", 1),
            "success_per_seed": success, "success_mean": sum(success) / len(success),
            "success_min": min(success), "collision_mean": sum(collision) / len(collision),
            "train_cpu_min_per_seed": [cost.get(row, {}).get(s, math.nan) for s in seeds]})
    return table


def write_seed_table(table: list[dict[str, Any]], out: str | Path) -> list[Path]:
    """``OUT.json``, ``OUT.csv`` and a markdown ``OUT.md`` of :func:`seed_table`."""
    csv_rows = [{"row": e["row"], "evaluation": e["evaluation"],
                 "seeds": " ".join(map(str, e["seeds"])), "sets": e["sets"],
                 "success_per_seed": " ".join(f"{v:.4f}" for v in e["success_per_seed"]),
                 "success_mean": f"{e['success_mean']:.4f}",
                 "success_min": f"{e['success_min']:.4f}",
                 "collision_mean": f"{e['collision_mean']:.4f}",
                 "train_cpu_min_per_seed": " ".join(f"{v:.1f}"
                                                    for v in e["train_cpu_min_per_seed"])}
                for e in table]
    lines = ["| row | evaluation | sets x 100 | success per seed | mean | **min** | collision "
             "| training CPU-min per seed |", "|---|---|---|---|---|---|---|---|"]
    for e in table:
        per = ", ".join(f"{s}: {v:.3f}" for s, v in zip(e["seeds"], e["success_per_seed"],
                                                        strict=True))
        cpu = ", ".join("–" if math.isnan(v) else f"{v:.1f}" for v in e["train_cpu_min_per_seed"])
        lines.append(f"| {e['row']} | {e['evaluation']} | {e['sets']} | {per} | "
                     f"{e['success_mean']:.3f} | **{e['success_min']:.3f}** | "
                     f"{e['collision_mean']:.3f} | {cpu} |")
    return write_table(out, table, csv_rows, "\n".join(lines))
