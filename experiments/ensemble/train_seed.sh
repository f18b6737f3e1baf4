#!/usr/bin/env bash
# Third seed for the own-checkpoint ensemble (2026-12-15): train the recipe exactly as
# experiments/recipe/study.yaml does (PLR, `fast`, std e^-1, reward x 1, 200k steps) for SEED,
# copying checkpoints/last.pt after updates 61, 74 and 86 (125k / 152k / 176k steps) to
# snap_uN.pt (as the study's run.snapshots now does itself); then the final pilot alone and its
# own-checkpoint ensemble (run_snapshots.sh), 1 x 100 on main/gen1/gen2/held-out.
#   bash experiments/ensemble/train_seed.sh 2027
set -euo pipefail
cd "$(dirname "$0")/../.."
seed=${1:?usage: train_seed.sh SEED}
run=runs/recipe/runs/control_s$seed; out=${OUT:-runs/ensemble}
export OMP_NUM_THREADS=1
mkdir -p "$run" "$out"
if [ ! -f "$run/checkpoints/final.pt" ]; then
  if [ -f "$run/checkpoints/last.pt" ]; then .venv/bin/passnav train --out "$run" --resume --no-progress &
  else .venv/bin/passnav train --preset fast --config experiments/plr_reward1/config.yaml \
      --seed "$seed" --out "$run" --no-progress & fi
  pid=$!
  while kill -0 $pid 2>/dev/null; do
    u=$(tail -n1 "$run/metrics.csv" 2>/dev/null | cut -d, -f1 || true)  # none yet at the start
    for t in 61 74 86; do
      [ "$u" = "$t" ] && [ ! -f "$run/snap_u$t.pt" ] && cp "$run/checkpoints/last.pt" "$run/snap_u$t.pt"
    done
    sleep 5
  done
  wait $pid
fi
[ -f "$out/final_s$seed.json" ] || .venv/bin/python experiments/ensemble/evaluate_ensemble.py \
  --policy "$run/checkpoints/final.pt" --levels levels/main --levels levels/gen1 \
  --levels levels/gen2 --levels levels/heldout --out "$out/final_s$seed.json" &
[ -f "$out/snapshots_s$seed.json" ] || bash experiments/ensemble/run_snapshots.sh "$seed" &
# Seed 2027 (trained 2026-12-15 05:34-06:14): this script's copy loop died at the start (a failing
# `tail` before metrics.csv existed; fixed above), so the 125k copy was missed; last.pt was
# copied by hand at update 64 (131k) and 74 / 86 by the same loop restarted, and the
# ensemble was evaluated with UPDATES="64 74 86" bash experiments/ensemble/run_snapshots.sh 2027.
wait
