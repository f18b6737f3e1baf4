#!/usr/bin/env bash
# One DAgger arm (issue: a camera pilot taught by a privileged teacher): train with CONFIG and
# SEED, then the screening evaluation: 3 x 100 deterministic episodes on levels/gen1,
# levels/gen2 and levels/heldout (step limit from each corridor's length), one worker.
# Resumable: finished steps are skipped. Results are copied to docs/data/dagger/NAME_sSEED.
# Usage: bash experiments/dagger/run.sh NAME CONFIG [SEED] [extra passnav train options]
#   bash experiments/dagger/run.sh base experiments/dagger/base.yaml 2024
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
name=$1; config=$2; seed=${3:-2024}; shift 3 || true
out=runs/dagger/${name}_s${seed}; data=docs/data/dagger/${name}_s${seed}
export OMP_NUM_THREADS=1  # one core per run, two runs side by side
if [ ! -f "$out/checkpoints/final.pt" ]; then
  if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
  else
    rm -rf "$out"  # a run killed before its first checkpoint
    $PN train --config "$config" --seed "$seed" --out "$out" --no-progress "$@"
  fi
fi
[ -f "$out/eval_screen.json" ] || $PN eval --policy "$out/checkpoints/final.pt" --seed 0 \
    --workers 1 --sets 3 --episodes 100 --levels levels/gen1 --levels levels/gen2 \
    --levels levels/heldout --out "$out/eval_screen"
mkdir -p "$data"
cp "$out"/config.yaml "$out"/metrics.csv "$out"/training_curves.png "$out"/eval_screen.* \
   "$out"/teacher_check.json "$data"/ 2>/dev/null || true
echo "screened $name seed $seed: $data"
