#!/usr/bin/env bash
# Screen, third part (2026-12-15): one training run's own checkpoints as the ensemble, so that
# one seed gives one pilot: the mean action of the copies of last.pt at 125k / 152k / 176k
# steps (snap_u61/u74/u86.pt from experiments/recipe/snapshots.sh) and final.pt (200k) of
# recipe seed SEED, 1 x 100 (seed 0) on main/gen1/gen2 and the held-out suite.
#   bash experiments/ensemble/run_snapshots.sh 2025
set -euo pipefail
cd "$(dirname "$0")/../.."
seed=$1
out=${OUT:-runs/ensemble}
run=runs/recipe/control_s$seed
mkdir -p "$out"
OMP_NUM_THREADS=1 .venv/bin/python experiments/ensemble/evaluate_ensemble.py \
  --policy $run/snap_u61.pt --policy $run/snap_u74.pt --policy $run/snap_u86.pt \
  --policy $run/checkpoints/final.pt \
  --levels levels/main --levels levels/gen1 --levels levels/gen2 --levels levels/heldout \
  --out "$out/snapshots_s$seed.json"
