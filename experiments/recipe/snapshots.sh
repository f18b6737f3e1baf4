#!/usr/bin/env bash
# Held-out success DURING training of the recipe (beside the sweep of
# experiments/recipe/study.yaml with --out runs/recipe): while the
# seeds train, copy checkpoints/last.pt after the updates UPDATES (default 37 49 61 74 86, i.e.
# ~75k ... 176k steps of 200k) to snap_uN.pt, then evaluate each copy 1 x 100 deterministic
# on levels/heldout (step limit from each corridor's length) and copy the evaluations to
# docs/data/recipe/control_sSEED/snapshots/. Run it next to the trainings; it ends when every
# seed has its final.pt. Usage: [UPDATES="37 49"] bash experiments/recipe/snapshots.sh SEED...
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
updates=${UPDATES:-37 49 61 74 86}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
while true; do
  done_all=1
  for s in "$@"; do
    run=runs/recipe/runs/control_s$s
    [ -f "$run/checkpoints/final.pt" ] || done_all=0
    u=$(tail -n1 "$run/metrics.csv" 2>/dev/null | cut -d, -f1 || true)  # none yet at the start
    for t in $updates; do
      [ "$u" = "$t" ] && [ ! -f "$run/snap_u$t.pt" ] && cp "$run/checkpoints/last.pt" "$run/snap_u$t.pt"
    done
  done
  [ $done_all = 1 ] && break
  sleep 5
done
for s in "$@"; do
  mkdir -p docs/data/recipe/control_s$s/snapshots
  for f in runs/recipe/runs/control_s$s/snap_u*.pt; do
    o=${f%.pt}_heldout
    [ -f "$o.json" ] || $PN eval --policy "$f" --seed 0 --workers 1 --sets 1 --episodes 100 \
        --max-steps auto --levels levels/heldout --out "$o"
    cp "$o.json" "$o.csv" docs/data/recipe/control_s$s/snapshots/
  done
done
