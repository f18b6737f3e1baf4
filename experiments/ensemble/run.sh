#!/usr/bin/env bash
# Screen (2026-12-15): the mean action of the recipe's three seed pilots (s2024 shipped,
# s2025/s2026 from experiments/recipe/study.yaml), 1 x 100 deterministic episodes, seed 0, auto
# step limit, on main/gen1/gen2 and the held-out suite; two processes, one core each.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-runs/ensemble}
mkdir -p "$out"
P="--policy policies/plr_reward1_s2024/policy.pt --policy runs/recipe/runs/control_s2025/checkpoints/final.pt --policy runs/recipe/runs/control_s2026/checkpoints/final.pt"
OMP_NUM_THREADS=1 .venv/bin/python experiments/ensemble/evaluate_ensemble.py $P \
  --levels levels/main --levels levels/gen1 --levels levels/gen2 --out "$out/seeds3_sets.json" &
OMP_NUM_THREADS=1 .venv/bin/python experiments/ensemble/evaluate_ensemble.py $P \
  --levels levels/heldout --out "$out/seeds3_heldout.json" &
wait
