#!/usr/bin/env bash
# Issue 4: does a longer PLR budget close the gap to the paper's held-out numbers?
# The PLR arm of the curriculum experiment (experiments/curriculum/study.yaml, seed 2024, 100k
# steps) continued to 200k steps with its own settings (`--resume --steps 200000`), then
# evaluated deterministically: levels/main, gen1, gen2 over 10 sets x 100 episodes, and, as in
# the curriculum experiment, 1 x 100 on the 100 held-out corridors and on main at 15 % noise.
# Resumable: finished steps are skipped. Usage: bash experiments/plr_long/run.sh [SEED]
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
seed=${1:-2024}
src=runs/curriculum/runs/plr_s${seed}; out=runs/plr200_s${seed}
HELDOUT=runs/curriculum/levels/heldout_s9000  # the curriculum study generates it
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}  # side by side with other runs: see docs/training.md
[ -f "$src/checkpoints/final.pt" ] || { echo "plr_long: $src/checkpoints/final.pt missing:" \
  "run passnav sweep --config experiments/curriculum/study.yaml --out runs/curriculum" >&2; exit 2; }
if [ ! -d "$out" ]; then  # a copy of the 100k run, without its 100k evaluations
  cp -r "$src" "$out" && rm -f "$out"/eval_sets.* "$out"/eval_noise15.*
fi
steps() { tail -1 "$out/metrics.csv" | cut -d, -f2; }
[ "$(steps)" -ge 200000 ] || $PN train --out "$out" --resume --steps 200000 --no-progress
ev=(--policy "$out/checkpoints/final.pt" --seed 0 --workers 2)
[ -f "$out/eval_10x100.json" ] || $PN eval "${ev[@]}" --sets 10 --episodes 100 \
    --levels levels/main --levels levels/gen1 --levels levels/gen2 --out "$out/eval_10x100"
[ -f "$out/eval_heldout.json" ] || $PN eval "${ev[@]}" --sets 1 --episodes 100 \
    --levels "$HELDOUT" --out "$out/eval_heldout"
[ -f "$out/eval_noise15.json" ] || $PN eval "${ev[@]}" --sets 1 --episodes 100 \
    --levels levels/main --noise 0.15 --out "$out/eval_noise15"
