#!/usr/bin/env bash
# The curriculum experiment of docs/results.md (issue 6): fixed levels/main vs ladder vs PLR
# (vs random corridors), 100k steps, seeds 2024 and 2025, then deterministic evaluation of
# each final policy. Resumable: finished runs and evaluations are skipped, interrupted runs
# are resumed. Usage: bash experiments/curriculum/run.sh [ARM_SEED ...]  (default: all)
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
BASE=(--preset fast --config experiments/curriculum/base.yaml --no-progress)
RUNS=("${@:-fixed_2024 ladder_2024 plr_2024 fixed_2025 ladder_2025 plr_2025 random_2024 random_2025}")
HELDOUT=runs/heldout_s9000
# 100 fresh held-out corridors: both shapes, the full offset range, a seed no run trains on.
[ -d "$HELDOUT" ] || $PN generate --shape mixed --count 100 --seed 9000 --out "$HELDOUT"
for run in ${RUNS[*]}; do
  arm=${run%_*}; seed=${run#*_}; out=runs/cur_${arm}_s${seed}
  extra=(); [ "$arm" = fixed ] || extra=(--curriculum "$arm")
  if [ ! -f "$out/checkpoints/final.pt" ]; then
    if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
    else $PN train "${BASE[@]}" "${extra[@]}" --seed "$seed" --out "$out"; fi
  fi
  ev=(--policy "$out/checkpoints/final.pt" --sets 1 --episodes 100 --seed 0 --workers 2)
  [ -f "$out/eval_sets.json" ] || $PN eval "${ev[@]}" --levels levels/main --levels levels/gen1 \
      --levels levels/gen2 --levels "$HELDOUT" --out "$out/eval_sets"
  [ -f "$out/eval_noise15.json" ] || $PN eval "${ev[@]}" --levels levels/main --noise 0.15 \
      --out "$out/eval_noise15"
done
