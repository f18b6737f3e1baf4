"""The screening table: one row per screened candidate (experiments/screen/study.yaml), from the
committed evaluation files in docs/data/screening/NAME_sSEED/eval_screen.json.

    .venv/bin/python experiments/screen/report.py            # writes docs/data/screening/summary.*

Writes ``summary.csv``, ``summary.json`` and ``summary.png`` (success per set, one bar group a
candidate) next to the runs, and prints the table as Markdown. Each figure is the mean and std
over the evaluation's sets (deterministic, seed 0; episode k uses seed k). The ``vs control``
column is the held-out success minus the control's at the same seed and budget.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

from passnav.core.figures import figure_png
from passnav.core.files import write_summary
from passnav.evaluation.breakdown import success_by_shade_pattern, success_by_walls

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "docs" / "data" / "screening"
SETS = ("levels/gen1", "levels/gen2", "levels/heldout")


def rows(data: Path = DATA) -> list[dict]:
    """One dict per screened run: name, seed, steps, and success mean/std per set."""
    out = []
    for run in sorted(p for p in data.iterdir() if (p / "eval_screen.json").is_file()):
        name, _, seed = run.name.rpartition("_s")
        results = json.loads((run / "eval_screen.json").read_text())["results"]
        by_set = {r["levels"]: r for r in results}
        with (run / "metrics.csv").open(newline="") as f:
            last = list(csv.DictReader(f))[-1]
        row = {"name": name, "seed": int(seed), "steps": int(float(last["global_step"])),
               "final_rollout_success": float(last["success_rate"] or "nan")}
        for s in SETS:
            key = s.split("/")[-1]
            row[f"{key}_success"] = by_set[s]["success"]["mean"]
            row[f"{key}_std"] = by_set[s]["success"]["std"]
            row[f"{key}_sets"] = by_set[s]["sets"]
        out.append(row)
        per_level = run / "heldout_per_level.json"
        held = by_set["levels/heldout"]
        if per_level.is_file():
            levels = json.loads(per_level.read_text())
            row["heldout_success_by_walls"] = by_walls(levels)
            row["heldout_success_by_shade_pattern"] = by_shade_pattern(levels)
        elif "per_level" in held:  # newer evaluations carry their per-corridor figures
            row["heldout_success_by_walls"] = success_by_walls(held["per_level"],
                                                               ROOT / held["levels"])
            row["heldout_success_by_shade_pattern"] = success_by_shade_pattern(
                held["per_level"], ROOT / held["levels"])
    control = {r["seed"]: r["heldout_success"] for r in out if r["name"] == "control"}
    for r in out:
        base = control.get(r["seed"])
        r["heldout_vs_control"] = None if base is None else r["heldout_success"] - base
    return out


def by_walls(per_level: dict, root: Path = ROOT) -> dict[str, float]:
    """Held-out success per wall count, from scripts/per_level_failures.py output (the same
    episodes as the screening evaluation)."""
    return success_by_walls({lv["level"]: lv for lv in per_level["levels"]},
                            root / per_level["meta"]["levels"])


def by_shade_pattern(per_level: dict, root: Path = ROOT) -> dict[str, float]:
    """Held-out success when the first and last walls share a shade band (odd wall counts:
    the 5-wall pattern) or not (even counts)."""
    return success_by_shade_pattern({lv["level"]: lv for lv in per_level["levels"]},
                                    root / per_level["meta"]["levels"])


def markdown(table: list[dict]) -> str:
    lines = ["| candidate | seed | steps | gen1 | gen2 | held-out | held-out vs control |",
             "|---|---|---|---|---|---|---|"]
    for r in table:
        vs = "–" if r["heldout_vs_control"] is None else f"{r['heldout_vs_control']:+.3f}"
        lines.append(
            f"| {r['name']} | {r['seed']} | {r['steps']:,} | "
            + " | ".join(f"{r[k + '_success']:.3f} ± {r[k + '_std']:.3f}"
                         for k in ("gen1", "gen2", "heldout"))
            + f" | {vs} |")
    walled = [r for r in table if "heldout_success_by_walls" in r]
    if walled:
        counts = sorted({int(k) for r in walled for k in r["heldout_success_by_walls"]})
        lines += ["", "| held-out success by walls | " + " | ".join(map(str, counts)) + " |",
                  "|---|" + "---|" * len(counts)]
        for r in walled:
            w = r["heldout_success_by_walls"]
            lines.append(f"| {r['name']} (s{r['seed']}) | "
                         + " | ".join(f"{w.get(str(c), float('nan')):.2f}" for c in counts) + " |")
        lines += ["", "| held-out success, first and last wall | same shade band | different |",
                  "|---|---|---|"]
        for r in walled:
            p = r["heldout_success_by_shade_pattern"]
            lines.append(f"| {r['name']} (s{r['seed']}) | {p['same']:.2f} | {p['different']:.2f} |")
    return "\n".join(lines)


def figure(table: list[dict]) -> bytes:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 3.6))
    width = 0.8 / max(1, len(table))
    for i, r in enumerate(table):
        xs = [j + i * width for j in range(len(SETS))]
        keys = [s.split("/")[-1] for s in SETS]
        ax.bar(xs, [r[f"{k}_success"] for k in keys], width,
               yerr=[r[f"{k}_std"] for k in keys], label=f"{r['name']} (s{r['seed']})")
    ax.set_xticks([j + width * (len(table) - 1) / 2 for j in range(len(SETS))])
    ax.set_xticklabels(["gen1", "gen2", "held-out (whole space)"])
    ax.set_ylim(0, 1.05)
    ax.axhline(0.95, color="0.5", ls=":", lw=1)
    ax.set_ylabel("deterministic success")
    ax.set_title("screening: 100k steps, one seed, 3 x 100 episodes per set")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return figure_png(fig)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=DATA)
    args = ap.parse_args(argv)
    table = rows(args.data)
    write_summary(args.data, table, table, {"summary.png": figure(table)})
    print(markdown(table))


if __name__ == "__main__":
    main()
