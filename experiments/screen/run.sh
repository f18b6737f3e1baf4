#!/usr/bin/env bash
# Screening of one candidate change (issue: a pilot that flies any corridor): 100k steps,
# one seed, then the screening evaluation: 3 x 100 deterministic episodes on levels/gen1,
# levels/gen2 and the held-out suite levels/heldout (step limit from each corridor's length).
# Each candidate is ONE change against the control (experiments/plr_reward1/config.yaml).
# Resumable: finished steps are skipped. Results are copied to docs/data/screening/NAME_sSEED.
# Usage: bash experiments/screen/run.sh NAME CONFIG [SEED]
#   bash experiments/screen/run.sh control experiments/plr_reward1/config.yaml
#   bash experiments/screen/run.sh whole_space experiments/whole_space/config.yaml
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
name=$1; config=$2; seed=${3:-2024}
out=runs/screen/${name}_s${seed}; data=docs/data/screening/${name}_s${seed}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}  # side by side with other runs: see docs/training.md
if [ ! -f "$out/checkpoints/final.pt" ]; then
  if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
  else $PN train --preset fast --config "$config" --steps 100000 --seed "$seed" --out "$out" \
      --no-progress; fi
fi
[ -f "$out/eval_screen.json" ] || $PN eval --policy "$out/checkpoints/final.pt" --seed 0 \
    --workers 2 --sets 3 --episodes 100 --max-steps auto --levels levels/gen1 \
    --levels levels/gen2 --levels levels/heldout --out "$out/eval_screen"
mkdir -p "$data"
cp "$out"/config.yaml "$out"/metrics.csv "$out"/training_curves.png "$out"/eval_screen.* "$data"/
[ -f "$out/curriculum_state.json" ] && cp "$out/curriculum_state.json" "$data"/
echo "screened $name seed $seed: $data"
