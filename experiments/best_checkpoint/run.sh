#!/usr/bin/env bash
# Does the run's own checkpoint selection help? best.pt (chosen during training on 10 episodes
# of levels/main every 5 updates: success, then reward) of recipe seeds 2025 and 2026, 1 x 100
# deterministic episodes (seed 0, step limit from each corridor) on main, gen1, gen2 and the
# held-out suite: the first set of the final pilots' eval_3x100 (experiments/recipe/study.yaml).
# Run on 2026-12-15 05:02-05:06 (as runs/bestpt/run.sh, the same commands).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-runs/best_checkpoint}
mkdir -p "$out"
one() {  # SEED
  f=runs/recipe/runs/control_s$1/checkpoints/best.pt
  OMP_NUM_THREADS=1 .venv/bin/passnav eval --policy "$f" --seed 0 --workers 1 --sets 1 \
    --episodes 100 --max-steps auto --levels levels/main --levels levels/gen1 --levels levels/gen2 \
    --out "$out/s$1_sets" > "$out/s$1_sets.log" 2>&1
  OMP_NUM_THREADS=1 .venv/bin/passnav eval --policy "$f" --seed 0 --workers 1 --sets 1 \
    --episodes 100 --max-steps auto --levels levels/heldout --out "$out/s$1_heldout" \
    > "$out/s$1_heldout.log" 2>&1
}
one 2025 & one 2026 & wait
