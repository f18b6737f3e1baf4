#!/usr/bin/env bash
# Reproduce docs/results.md's paper tables with the shipped policy (2-core CPU: ~30 min).
#   bash experiments/paper/run.sh [POLICY]
set -euo pipefail
cd "$(dirname "$0")/../.."
policy=${1:-policies/paper_s2024/policy.pt}
out=$(dirname "$policy")
export COLUMNS=140
# Table 3: main, gen1 (moved), gen2 (moved + spheres), 25 sets x 100 episodes, deterministic
.venv/bin/passnav eval --policy "$policy" --levels levels/main --levels levels/gen1 \
  --levels levels/gen2 --sets 25 --episodes 100 --workers 2 --out "$out/eval_25x100"
# Table 4: image noise 5/10/15 %, 10 sets x 100 episodes on the training corridors
.venv/bin/passnav robustness --policy "$policy" --noise 0.05 --noise 0.1 --noise 0.15 \
  --levels levels/main --sets 10 --episodes 100 --workers 2 --out "$out/noise"
# Cost table, CPU
.venv/bin/passnav bench --out docs/data/bench_cpu
