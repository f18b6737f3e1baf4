"""A study's report: every evaluation of every row, per seed, with the mean and the minimum
over seeds (the minimum is the claim), and the training cost per seed.

``passnav sweep`` writes it after every finished run as ``OUT/seeds.{json,csv,md}``, read
from the runs' ``result.json`` alone, so the same command on the committed results rewrites
the same bytes.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from passnav.core.files import write_table


def seed_table(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (study row, evaluation): success per seed, mean, min; collision mean;
    and the training CPU minutes per seed (when the runs recorded them)."""
    groups: dict[tuple[str, str], dict[int, dict[str, Any]]] = {}
    cost: dict[str, dict[int, float]] = {}
    for r in results:
        if r.get("status") != "ok":
            continue
        for key, ev in r["eval"].items():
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
