#!/usr/bin/env bash
# Confirmation of the pilot (issue: a camera pilot taught by a privileged teacher), one seed:
# train the `dagger_pilot` preset exactly as a user does (`passnav train --curriculum`: DAgger from
# the scripted teacher, 80k env steps), then evaluate the final pilot deterministically:
#   SETS x 100 on levels/main, gen1, gen2 and levels/heldout (step limit from each corridor);
#   NSETS x 100 on levels/main at 5 / 10 / 15 % image noise (`passnav noise-test`, Table 4);
#   NSETS x 100 on levels/heldout with wind gusts 1.0 m/s^2 and camera tilt 0.1 rad/(m/s^2).
# Resumable: finished steps are skipped. Results are copied to docs/data/pilot/sSEED.
# Usage: [SETS=10] [NSETS=10] [WORKERS=1] [RUN=dir] bash experiments/dagger/confirm.sh SEED
#   RUN evaluates an existing run directory of the pilot recipe instead (seed 2024: the
#   screen's blend arm, runs/dagger/blend_s2024).
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
seed=${1:?usage: confirm.sh SEED}; sets=${SETS:-10}; nsets=${NSETS:-10}; workers=${WORKERS:-1}
out=${RUN:-runs/pilot/s${seed}}; data=docs/data/pilot/s${seed}
export OMP_NUM_THREADS=1  # one core per seed, two seeds side by side
mkdir -p "$data"
if [ ! -f "$out/checkpoints/final.pt" ]; then
  start=$(date +%s)
  if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
  else rm -rf "$out"; mkdir -p "$out"; /usr/bin/time -f '%U %S %e' -o "$out.time" \
      $PN train --curriculum --seed "$seed" --out "$out" --no-progress; fi
  read -r user sys wall < "$out.time" || true
  echo "{\"seed\": $seed, \"train_cpu_s\": $user, \"train_sys_s\": $sys, \"train_wall_s\": $wall, \"machine\": \"2 cores, CPU only, beside other runs (wall > CPU)\", \"finished\": \"$(date -u +%FT%TZ)\"}" > "$out/train_time.json"
fi
cp "$out"/config.yaml "$out"/metrics.csv "$out"/training_curves.png "$out"/teacher_check.json \
   "$out"/train_time.json "$data"/ 2>/dev/null || true
ev=(--policy "$out/checkpoints/final.pt" --seed 0 --workers "$workers" --episodes 100)
[ -f "$out/eval_${sets}x100.json" ] || $PN eval "${ev[@]}" --sets "$sets" \
    --levels levels/main --levels levels/gen1 --levels levels/gen2 --levels levels/heldout \
    --out "$out/eval_${sets}x100"
cp "$out"/eval_${sets}x100.* "$data"/
[ -f "$out/wind_tilt_${nsets}x100.json" ] || $PN eval "${ev[@]}" --sets "$nsets" --wind 1.0 \
    --tilt 0.1 --levels levels/heldout --out "$out/wind_tilt_${nsets}x100"
cp "$out"/wind_tilt_${nsets}x100.* "$data"/
[ -f "$out/noise_${nsets}x100/robustness.json" ] || $PN noise-test "${ev[@]}" --sets "$nsets" \
    --noise 0.05 --noise 0.1 --noise 0.15 --levels levels/main --out "$out/noise_${nsets}x100"
mkdir -p "$data/noise_${nsets}x100"
cp "$out/noise_${nsets}x100"/*.json "$out/noise_${nsets}x100"/*.csv "$out/noise_${nsets}x100"/*.png \
   "$data/noise_${nsets}x100"/ 2>/dev/null || true
echo "pilot seed $seed: $data"
