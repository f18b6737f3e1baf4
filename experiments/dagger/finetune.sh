#!/usr/bin/env bash
# Phase 3: PPO fine-tuning of a DAgger student (experiments/dagger/finetune.yaml), then the
# screening evaluation (3 x 100 on levels/gen1, gen2, heldout, one worker).
# Usage: bash experiments/dagger/finetune.sh NAME STUDENT_POLICY SEED [CONFIG]
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
name=$1; student=$2; seed=$3; config=${4:-experiments/dagger/finetune.yaml}
out=runs/dagger/${name}_s${seed}; data=docs/data/dagger/${name}_s${seed}
export OMP_NUM_THREADS=1
if [ ! -f "$out/checkpoints/final.pt" ]; then
  if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
  else rm -rf "$out"; $PN train --preset fast --config "$config" --init "$student" \
      --seed "$seed" --out "$out" --no-progress; fi
fi
[ -f "$out/eval_screen.json" ] || $PN eval --policy "$out/checkpoints/final.pt" --seed 0 \
    --workers 1 --sets 3 --episodes 100 --levels levels/gen1 --levels levels/gen2 \
    --levels levels/heldout --out "$out/eval_screen"
mkdir -p "$data"
cp "$out"/config.yaml "$out"/metrics.csv "$out"/training_curves.png "$out"/eval_screen.* "$data"/
echo "fine-tuned $name seed $seed: $data"
