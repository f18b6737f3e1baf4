#!/usr/bin/env bash
# Issue 4: PLR + reward x1 (experiments/plr_reward1/config.yaml), 200k steps, then the issue's
# deterministic evaluation: levels/main, gen1, gen2 over SETS (default 10) x 100 episodes, and
# 1 x 100 on the curriculum experiment's 100 held-out corridors (seed 9000).
# Resumable: finished steps are skipped. Usage: [SETS=10] bash experiments/plr_reward1/run.sh [SEED]
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
seed=${1:-2024}; sets=${SETS:-10}
out=runs/plr_reward1_s${seed}; HELDOUT=runs/heldout_s9000
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}  # side by side with other runs: see docs/training.md
[ -d "$HELDOUT" ] || $PN generate --shape mixed --count 100 --seed 9000 --out "$HELDOUT"
if [ ! -f "$out/checkpoints/final.pt" ]; then
  if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
  else $PN train --preset fast --config experiments/plr_reward1/config.yaml --seed "$seed" \
      --out "$out" --no-progress; fi
fi
ev=(--policy "$out/checkpoints/final.pt" --seed 0 --workers 2)
[ -f "$out/eval_${sets}x100.json" ] || $PN eval "${ev[@]}" --sets "$sets" --episodes 100 \
    --levels levels/main --levels levels/gen1 --levels levels/gen2 --out "$out/eval_${sets}x100"
[ -f "$out/eval_heldout.json" ] || $PN eval "${ev[@]}" --sets 1 --episodes 100 \
    --levels "$HELDOUT" --out "$out/eval_heldout"
