#!/usr/bin/env bash
# Confirmation of the recipe (issue: a pilot that flies any corridor), one seed: train
# experiments/plr_reward1/config.yaml (PLR over generated 5-wall corridors, `fast` preset,
# action std e^-1, reward x 1) for its full 200k steps, then evaluate deterministically:
#   SETS x 100 on levels/main, gen1, gen2 and the held-out suite levels/heldout (step limit
#   from each corridor's length), and SETS x 100 on levels/main at 5 / 10 / 15 % image noise
#   (`passnav noise-test`: Table 4, with the action-distribution figures).
# Resumable: finished steps are skipped. Results are copied to docs/data/recipe/control_sSEED.
# Usage: [SETS=3] [WORKERS=2] [POLICY=path/to/policy.pt] bash experiments/recipe/run.sh SEED
#   POLICY skips training and evaluates that file (seed 2024: policies/plr_reward1_s2024).
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
seed=${1:?usage: run.sh SEED}; sets=${SETS:-3}; workers=${WORKERS:-2}
out=runs/recipe/control_s${seed}; data=docs/data/recipe/control_s${seed}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}  # side by side with other runs: see docs/training.md
mkdir -p "$out" "$data"
if [ -n "${POLICY:-}" ]; then
  policy=$POLICY
else
  policy=$out/checkpoints/final.pt
  if [ ! -f "$policy" ]; then
    if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
    else $PN train --preset fast --config experiments/plr_reward1/config.yaml --seed "$seed" \
        --out "$out" --no-progress; fi
  fi
  cp "$out"/config.yaml "$out"/metrics.csv "$out"/training_curves.png "$out"/curriculum_state.json \
     "$data"/
fi
ev=(--policy "$policy" --seed 0 --workers "$workers" --sets "$sets" --episodes 100)
[ -f "$out/eval_${sets}x100.json" ] || $PN eval "${ev[@]}" --max-steps auto \
    --levels levels/main --levels levels/gen1 --levels levels/gen2 --levels levels/heldout \
    --out "$out/eval_${sets}x100"
cp "$out"/eval_${sets}x100.* "$data"/
[ -f "$out/noise_${sets}x100/robustness.json" ] || $PN noise-test "${ev[@]}" \
    --noise 0.05 --noise 0.1 --noise 0.15 --levels levels/main --out "$out/noise_${sets}x100"
mkdir -p "$data/noise_${sets}x100"
cp "$out/noise_${sets}x100"/*.json "$out/noise_${sets}x100"/*.csv "$out/noise_${sets}x100"/*.png \
   "$data/noise_${sets}x100"/ 2>/dev/null || true
echo "recipe seed $seed: $data"
