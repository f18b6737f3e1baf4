"""Collect the configurations of the trainer's real result (the ablation and the longer PLR
runs of issue 4, "closing the gap on the paper's protocol") into one table and figure.

    .venv/bin/python experiments/ablation/report.py [--out docs/data/ablation]

Reads, for each configuration and seed in ``CONFIGS`` below (in table order; missing ones are
skipped), the committed ``metrics.csv`` of its run and a deterministic ``passnav eval`` of its
final policy on levels/main, gen1 and gen2 (sets x 100 episodes; the run folders are the
shipped policies/ or docs/data/ablation/NAME/). Writes OUT/summary.csv (one row per run),
summary.json (the same, with each set's per-set successes) and summary.png (success on each
set, mean ± std over sets, beside the paper's), and prints the markdown table of
docs/results.md.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import sys
from pathlib import Path

import numpy as np

from passnav.core.figures import figure_png
from passnav.core.files import atomic_write_bytes
from passnav.training.curves import read_metrics

SETS = {"levels/main": "main", "levels/gen1": "gen1", "levels/gen2": "gen2"}
PAPER = {"main": (0.978, 0.037), "gen1": (0.981, 0.026), "gen2": (0.971, 0.041)}
D = "docs/data/ablation"
# name -> (label, what differs, run folder with metrics.csv + config.yaml, its evaluation
# JSON(s))
CONFIGS = {
    "paper_s2024": ("paper", "Table 1 exactly", "policies/paper_s2024",
                    "policies/paper_s2024/eval_25x100.json"),
    "no_fast_s2024": ("paper + reward x0.1 + std e^-1", "fast_tuned without the fast preset",
                      "policies/tuned_s2024", "policies/tuned_s2024/eval_10x100.json"),
    "no_reward_scale_s2024": ("fast + std e^-1", "fast_tuned without the reward scale",
                              f"{D}/no_reward_scale_s2024",
                              f"{D}/no_reward_scale_s2024/eval_10x100.json"),
    "no_reward_scale_s2025": ("fast + std e^-1", "fast_tuned without the reward scale",
                              f"{D}/no_reward_scale_s2025",
                              f"{D}/no_reward_scale_s2025/eval_10x100.json"),
    "no_action_std_s2024": ("fast + reward x0.1", "fast_tuned without the action std",
                            f"{D}/no_action_std_s2024",
                            f"{D}/no_action_std_s2024/eval_3x100.json"),
    "value_coef_s2024": ("fast + reward x0.1 + std e^-1, vf_coef 100",
                         "fast_tuned with the value gradient of reward x1",
                         f"{D}/value_coef_s2024", f"{D}/value_coef_s2024/eval_3x100.json"),
    "fast_tuned_s2024": ("fast + reward x0.1 + std e^-1", "all three changes",
                         "policies/fast_tuned_s2024",
                         "policies/fast_tuned_s2024/eval_sets.json"),
    "plr200_s2024": ("fast_tuned + PLR, 200k", "generated corridors, 2x budget",
                     f"{D}/plr200_s2024",
                     (f"{D}/plr200_s2024/eval_10x100.json", f"{D}/plr200_s2024/eval_heldout.json")),
    "plr_reward1_s2024": ("fast + std e^-1 + PLR, 200k", "PLR with the reward at x1",
                          "policies/plr_reward1_s2024",
                          ("policies/plr_reward1_s2024/eval_10x100.json",
                           "policies/plr_reward1_s2024/eval_heldout.json")),
    "plr_reward1_s2025": ("fast + std e^-1 + PLR, 200k", "PLR with the reward at x1",
                          f"{D}/plr_reward1_s2025",
                          (f"{D}/plr_reward1_s2025/eval_10x100.json",
                           f"{D}/plr_reward1_s2025/eval_heldout.json")),
}


def eval_paths(name: str) -> tuple[str, ...]:
    """The evaluation JSON file(s) of configuration ``name``."""
    ev_path = CONFIGS[name][3]
    return (ev_path,) if isinstance(ev_path, str) else ev_path


def row(root: Path, name: str) -> dict:
    label, note, run, _ = CONFIGS[name]
    metrics = read_metrics(root / run / "metrics.csv")
    paths = eval_paths(name)
    evals = [json.loads((root / p).read_text()) for p in paths]
    ev = {"meta": evals[0]["meta"], "results": [r for e in evals for r in e["results"]]}
    out: dict = {"name": name, "config": label, "note": note,
                 "seed": int(name.rsplit("_s", 1)[1]),
                 "steps": int(metrics[-1]["global_step"]),
                 "final_rollout_success": metrics[-1]["success_rate"],
                 "train_min": sum(r["rollout_s"] + r["optimize_s"] for r in metrics) / 60,
                 "sets": ev["meta"]["sets"], "episodes": ev["meta"]["episodes"],
                 "eval": list(paths)}
    for res in ev["results"]:
        key = SETS.get(res["levels"], "heldout")  # the 100 held-out generated corridors
        out[f"{key}_success"] = res["success"]["mean"]
        out[f"{key}_success_std"] = res["success"]["std"]
        out[f"{key}_collision"] = res["collision"]["mean"]
        out[f"{key}_length"] = res["length"]["mean"]
        out[f"{key}_per_set"] = [s["success"] for s in res["per_set"]]
    return out


def figure(rows: list[dict]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(11, 4.2))
    width = 0.8 / (len(rows) + 1)
    x = np.arange(len(SETS))
    for i, r in enumerate(rows):
        means = [r[f"{s}_success"] for s in SETS.values()]
        stds = [r[f"{s}_success_std"] for s in SETS.values()]
        ax.bar(x + i * width, means, width, yerr=stds, capsize=2,
               label=f"{r['config']} (s{r['seed']})")
    ax.bar(x + len(rows) * width, [PAPER[s][0] for s in SETS.values()], width,
           yerr=[PAPER[s][1] for s in SETS.values()], capsize=2, color="black", label="paper")
    ax.axhline(0.97, color="gray", ls="--", lw=1)
    ax.set_xticks(x + len(rows) * width / 2, [f"levels/{s}" for s in SETS.values()])
    ax.set_ylabel("deterministic success rate")
    ax.set_ylim(0, 1.05)
    ax.set_title("Trained on levels/main (PLR: on generated corridors); mean ± std over sets")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return figure_png(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=Path, default=Path("."), help="Repository root.")
    ap.add_argument("--out", type=Path, default=Path(D), help="Where summary.* go.")
    args = ap.parse_args(argv)
    names = [n for n in CONFIGS if all((args.root / p).exists() for p in eval_paths(n))]
    if not names:
        print(f"error: {args.root}: no evaluation of any configuration found", file=sys.stderr)
        return 2
    rows = [row(args.root, n) for n in names]
    flat = [{k: v for k, v in r.items() if not k.endswith("_per_set")} for r in rows]
    buf = io.StringIO()
    fields = list(dict.fromkeys(k for r in flat for k in r))  # held-out columns: PLR runs only
    writer = csv.DictWriter(buf, fieldnames=fields)
    writer.writeheader()
    writer.writerows(flat)
    atomic_write_bytes(args.out / "summary.csv", buf.getvalue().encode())
    atomic_write_bytes(args.out / "summary.json", json.dumps(rows, indent=1).encode())
    atomic_write_bytes(args.out / "summary.png", figure(rows))
    print("| configuration | seed | steps | sets × episodes | main | gen1 | gen2 | held-out 100 (1 × 100) | "
          "final rollout success | train min |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        cells = " | ".join(f"{r[f'{s}_success']:.3f} ± {r[f'{s}_success_std']:.3f}"
                           if f"{s}_success" in r else "–" for s in (*SETS.values(), "heldout"))
        print(f"| {r['config']} | {r['seed']} | {r['steps']:,} | {r['sets']} × {r['episodes']} | "
              f"{cells} | {r['final_rollout_success']:.2f} | {r['train_min']:.1f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
