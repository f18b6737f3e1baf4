#!/usr/bin/env bash
# Screen, second part (2026-12-15): (A) sets 2-3 of the three-seed ensemble (episodes 100-299,
# i.e. --seed 100 --episodes 200, the episodes of the single pilots' 3 x 100 evaluations after
# the first set); (B) the three two-seed ensembles, 1 x 100 (seed 0), and the three-seed
# ensemble on main under image noise 0.05/0.10/0.15, 1 x 100. Two processes, one core each.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-runs/ensemble}
mkdir -p "$out"
E="OMP_NUM_THREADS=1 .venv/bin/python experiments/ensemble/evaluate_ensemble.py"
S4=policies/plr_reward1_s2024/policy.pt
S5=runs/recipe/runs/control_s2025/checkpoints/final.pt
S6=runs/recipe/runs/control_s2026/checkpoints/final.pt
SETS="--levels levels/main --levels levels/gen1 --levels levels/gen2 --levels levels/heldout"
(
  eval $E --policy $S4 --policy $S5 --policy $S6 $SETS --seed 100 --episodes 200 --out "$out/seeds3_sets23.json"
) &
(
  eval $E --policy $S4 --policy $S5 $SETS --out "$out/pair_s2024_s2025.json"
  eval $E --policy $S4 --policy $S6 $SETS --out "$out/pair_s2024_s2026.json"
  eval $E --policy $S5 --policy $S6 $SETS --out "$out/pair_s2025_s2026.json"
  for n in 0.05 0.1 0.15; do
    eval $E --policy $S4 --policy $S5 --policy $S6 --levels levels/main --noise $n --out "$out/seeds3_noise$n.json"
  done
) &
wait
