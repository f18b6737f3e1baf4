"""Print docs/results.md tables (markdown) from eval/robustness JSON files, paper beside ours.

    .venv/bin/python experiments/paper/results_tables.py eval policies/paper_s2024/eval_25x100.json
    .venv/bin/python experiments/paper/results_tables.py noise policies/paper_s2024/noise/robustness.json
    .venv/bin/python experiments/paper/results_tables.py bench docs/data/bench_cpu.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

PAPER_T3 = {"main": (0.978, 0.037), "gen1": (0.981, 0.026), "gen2": (0.971, 0.041)}
PAPER_T4 = {0.05: 0.954, 0.10: 0.913, 0.15: 0.762}


def pm(stat, d=3):
    return f"{stat['mean']:.{d}f} ± {stat['std']:.{d}f}"


def main() -> None:
    kind, path = sys.argv[1], Path(sys.argv[2])
    data = json.loads(path.read_text())
    if kind in ("eval", "noise"):
        first = "levels" if kind == "eval" else "noise"
        timeout = " timeout |" if kind == "eval" else ""
        print(f"| {first} | sets × episodes | avg length | avg reward | success | collision |"
              f"{timeout} paper success |")
        print("|---" * (8 if kind == "eval" else 7) + "|")
        for r in data["results"]:
            if kind == "eval":
                label, paper = f"`{r['levels']}`", PAPER_T3.get(Path(r["levels"]).name)
                ps = f"{paper[0]:.3f} ± {paper[1]:.3f}" if paper else "–"
                extra = f" {pm(r['timeout'])} |"
            else:
                label, extra = f"{r['noise']:.0%}", ""
                ps = f"{PAPER_T4.get(round(r['noise'], 2), float('nan')):.3f}"
            print(f"| {label} | {r['sets']} × {r['episodes_per_set']} | {pm(r['length'], 1)} | "
                  f"{pm(r['reward'], 1)} | **{pm(r['success'])}** | {pm(r['collision'])} |"
                  f"{extra} {ps} |")
    elif kind == "bench":
        print("| stack | parameters (= paper) | torch ms, batch 1 | ONNX ms | decisions/s "
              "(with rendering) | memory MB (params + activations) |")
        print("|---|---|---|---|---|---|")
        for r in data["rows"]:
            same = "yes" if r["params"] == data["paper"][str(r["stack"])]["params"] else "NO"
            print(f"| {r['stack']} | {r['params']:,} ({same}) | {r['inference_ms']:.3f} | "
                  f"{r.get('onnx_ms', float('nan')):.3f} | {r['decisions_per_s']:.1f} | "
                  f"{r['memory_mb']:.2f} |")


if __name__ == "__main__":
    main()
