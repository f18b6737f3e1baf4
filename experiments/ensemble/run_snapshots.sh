#!/usr/bin/env bash
# Screen, third part (2026-12-15): one training run's own checkpoints as the ensemble, so that
# one seed gives one pilot: the mean action of the copies of last.pt at 125k / 152k / 176k
# steps (checkpoints/update_0061/0074/0086.pt, kept by run.snapshots of
# experiments/recipe/study.yaml; the committed runs' copies were snap_uN.pt beside checkpoints/)
# and final.pt (200k) of recipe seed SEED, 1 x 100 (seed 0) on main/gen1/gen2 and held-out.
#   bash experiments/ensemble/run_snapshots.sh 2025
# UPDATES="64 74 86": other copies (seed 2027: its 125k copy was missed, see train_seed.sh).
# SETS23=1: episodes 100-299 instead (--seed 100 --episodes 200, the single pilots' sets 2-3),
# written to snapshots_sSEED_sets23.json.
set -euo pipefail
cd "$(dirname "$0")/../.."
seed=$1
out=${OUT:-runs/ensemble}
run=runs/recipe/runs/control_s$seed
mkdir -p "$out"
if [ -n "${SETS23:-}" ]; then more=(--seed 100 --episodes 200); name=snapshots_s${seed}_sets23
else more=(); name=snapshots_s$seed; fi
members=()
for u in ${UPDATES:-61 74 86}; do
  snap=$(printf "%s/checkpoints/update_%04d.pt" "$run" "$u")
  [ -f "$snap" ] || snap=$run/snap_u$u.pt
  members+=(--policy "$snap")
done
OMP_NUM_THREADS=1 .venv/bin/python experiments/ensemble/evaluate_ensemble.py \
  "${members[@]}" --policy "$run/checkpoints/final.pt" \
  --levels levels/main --levels levels/gen1 --levels levels/gen2 --levels levels/heldout \
  "${more[@]}" --out "$out/$name.json"
