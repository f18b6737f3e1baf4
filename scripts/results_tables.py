"""Print docs/results.md tables (markdown) from eval/robustness JSON files, paper beside ours.

    .venv/bin/python scripts/results_tables.py eval policies/paper_s2024/eval_25x100.json
    .venv/bin/python scripts/results_tables.py noise policies/paper_s2024/noise/robustness.json
    .venv/bin/python scripts/results_tables.py bench docs/data/bench_cpu.json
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
    if kind == "eval":
        print("| levels | sets × episodes | avg length | avg reward | success | collision | "
              "timeout | paper success |")
        print("|---|---|---|---|---|---|---|---|")
        for r in data["results"]:
            name = Path(r["levels"]).name
            paper = PAPER_T3.get(name)
            ps = f"{paper[0]:.3f} ± {paper[1]:.3f}" if paper else "–"
            print(f"| `{r['levels']}` | {r['sets']} × {r['episodes_per_set']} | "
                  f"{pm(r['length'], 1)} | {pm(r['reward'], 1)} | **{pm(r['success'])}** | "
                  f"{pm(r['collision'])} | {pm(r['timeout'])} | {ps} |")
    elif kind == "noise":
        print("| noise | sets × episodes | avg length | avg reward | success | collision | "
              "paper success |")
        print("|---|---|---|---|---|---|---|")
        for r in data["results"]:
            paper = PAPER_T4.get(round(r["noise"], 2), float("nan"))
            print(f"| {r['noise']:.0%} | {r['sets']} × {r['episodes_per_set']} | "
                  f"{pm(r['length'], 1)} | {pm(r['reward'], 1)} | **{pm(r['success'])}** | "
                  f"{pm(r['collision'])} | {paper:.3f} |")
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
