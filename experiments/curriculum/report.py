"""Collect the curriculum experiment (experiments/curriculum/study.yaml) into data and a figure.

    .venv/bin/python experiments/curriculum/report.py runs/curriculum/runs [--out docs/data/curriculum]

Reads RUNS_DIR/<arm>_s<seed>/ (the study's runs; the old script's were cur_<arm>_s<seed>)
{metrics.csv, eval_sets.json, eval_noise15.json,
curriculum_state.json}; writes OUT.csv (one row per run), OUT.json (per run and per arm:
mean ± std over seeds), OUT_curves.png (evaluation success on levels/main, rollout success
and ladder stage against steps) and prints the markdown tables of docs/results.md.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import re
from pathlib import Path

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.training.curves import read_metrics

SETS = {"levels/main": "main", "levels/gen1": "gen1", "levels/gen2": "gen2"}
PAPER = {"main": 0.978, "gen1": 0.981, "gen2": 0.971, "noise15": 0.762}
ARMS = ("fixed", "ladder", "plr", "random")


def first_reach(rows: list[dict[str, float]], key: str, threshold: float) -> float:
    for r in rows:
        if not math.isnan(r.get(key, math.nan)) and r[key] >= threshold:
            return r["global_step"]
    return math.nan


def run_row(run: Path) -> dict:
    arm, seed = re.fullmatch(r"(?:cur_)?(\w+?)_s(\d+)", run.name).groups()
    rows = read_metrics(run / "metrics.csv")
    out: dict = {"arm": arm, "seed": int(seed), "steps": int(rows[-1]["global_step"]),
                 "train_min": sum(r["rollout_s"] + r["optimize_s"] for r in rows) / 60,
                 "steps_to_eval_0.9": first_reach(rows, "eval_success_rate", 0.9),
                 "best_eval_main": float(np.nanmax([r["eval_success_rate"] for r in rows])),
                 "final_rollout_success": rows[-1]["success_rate"]}
    for res in json.loads((run / "eval_sets.json").read_text())["results"]:
        name = SETS.get(res["levels"], "heldout")
        out[f"{name}_success"] = res["success"]["mean"]
        out[f"{name}_collision"] = res["collision"]["mean"]
    noise = json.loads((run / "eval_noise15.json").read_text())["results"][0]
    out["noise15_success"], out["noise15_collision"] = noise["success"]["mean"], noise["collision"]["mean"]
    state = run / "curriculum_state.json"
    if state.exists() and "stage" in (s := json.loads(state.read_text())):
        out["final_stage"] = s["stage"]
    return out


METRICS = ("main_success", "gen1_success", "gen2_success", "heldout_success", "noise15_success",
           "main_collision", "gen1_collision", "gen2_collision", "heldout_collision",
           "noise15_collision", "steps_to_eval_0.9", "train_min")


def summarize(rows: list[dict]) -> dict:
    arms = {}
    for arm in ARMS:
        mine = [r for r in rows if r["arm"] == arm]
        if not mine:
            continue
        arms[arm] = {"seeds": [r["seed"] for r in mine]}
        for m in METRICS:
            vals = np.array([r.get(m, math.nan) for r in mine], float)
            ok = vals[~np.isnan(vals)]
            arms[arm][m] = {"mean": float(ok.mean()) if len(ok) else math.nan,
                            "std": float(ok.std()) if len(ok) else math.nan,
                            "reached": int(len(ok))}
    return arms


def plot(runs: list[Path], out_png: Path) -> None:
    from matplotlib.figure import Figure

    colors = {"fixed": "tab:gray", "ladder": "tab:blue", "plr": "tab:orange", "random": "tab:green"}
    fig = Figure(figsize=(13, 4), layout="constrained")
    ax_eval, ax_roll, ax_stage = fig.subplots(1, 3)
    for run in runs:
        arm, seed = re.fullmatch(r"(?:cur_)?(\w+?)_s(\d+)", run.name).groups()
        rows = read_metrics(run / "metrics.csv")
        steps = np.array([r["global_step"] for r in rows])
        style = "-" if seed.endswith("4") else "--"
        ev = np.array([r["eval_success_rate"] for r in rows])
        keep = ~np.isnan(ev)
        ax_eval.plot(steps[keep], ev[keep], style, color=colors[arm], label=f"{arm} s{seed}")
        ax_roll.plot(steps, [r["success_rate"] for r in rows], style, color=colors[arm])
        stage = np.array([r.get("cur_stage", math.nan) for r in rows])
        if not np.isnan(stage).all():
            ax_stage.step(steps, stage, style, color=colors[arm], where="post", label=f"{arm} s{seed}")
    ax_eval.axhline(0.9, color="k", lw=0.6, ls=":")
    for ax, title in ((ax_eval, "eval success, levels/main (10 episodes)"),
                      (ax_roll, "rollout success (training levels)"),
                      (ax_stage, "ladder stage")):
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("env steps")
        ax.grid(alpha=0.3)
    ax_eval.legend(fontsize=7)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    atomic_write_bytes(out_png, buf.getvalue())


def pm(stat: dict, d: int = 2) -> str:
    if math.isnan(stat["mean"]):
        return "—"
    return f"{stat['mean']:.{d}f} ± {stat['std']:.{d}f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="?", type=Path, default=Path("runs"))
    ap.add_argument("--out", type=Path, default=Path("docs/data/curriculum"))
    args = ap.parse_args()
    runs = sorted(p for p in args.runs.glob("*_s*") if (p / "eval_noise15.json").exists())
    rows = [run_row(p) for p in runs]
    arms = summarize(rows)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    cols = sorted({k for r in rows for k in r}, key=lambda k: (k not in ("arm", "seed"), k))
    buf = io.StringIO()
    w = csv.DictWriter(buf, cols)
    w.writeheader()
    w.writerows(rows)
    atomic_write_bytes(args.out.with_suffix(".csv"), buf.getvalue().encode())
    atomic_write_bytes(args.out.with_suffix(".json"),
                       json.dumps({"runs": rows, "arms": arms}, indent=1).encode())
    plot(runs, args.out.with_name(args.out.name + "_curves.png"))
    print("| arm | seeds | main | gen1 | gen2 | held-out 100 | main, 15 % noise | steps to 0.9 eval |")
    print("|---|---|---|---|---|---|---|---|")
    for arm, a in arms.items():
        reach = a["steps_to_eval_0.9"]
        reach_s = (f"{reach['mean'] / 1000:.0f}k ({reach['reached']}/{len(a['seeds'])} seeds)"
                   if reach["reached"] else f"never (0/{len(a['seeds'])})")
        print(f"| {arm} | {len(a['seeds'])} | {pm(a['main_success'])} | {pm(a['gen1_success'])} | "
              f"{pm(a['gen2_success'])} | {pm(a['heldout_success'])} | {pm(a['noise15_success'])} | "
              f"{reach_s} |")
    print(f"| paper (fixed, 100k) | 1 | {PAPER['main']} | {PAPER['gen1']} | {PAPER['gen2']} | — | "
          f"{PAPER['noise15']} | — |")
    print()
    print("| arm | collision main | gen1 | gen2 | held-out | noise 15 % | train min |")
    print("|---|---|---|---|---|---|---|")
    for arm, a in arms.items():
        print(f"| {arm} | {pm(a['main_collision'])} | {pm(a['gen1_collision'])} | "
              f"{pm(a['gen2_collision'])} | {pm(a['heldout_collision'])} | "
              f"{pm(a['noise15_collision'])} | {pm(a['train_min'], 1)} |")


if __name__ == "__main__":
    main()
