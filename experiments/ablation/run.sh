#!/usr/bin/env bash
# The ablation of docs/results.md (issue 4): the best configuration on the paper's protocol
# (fast preset + reward x0.1 + initial action std e^-1, trained on levels/main, seed 2024)
# with each of the three changes undone, one at a time:
#   no_fast         = examples/configs/tuned.yaml (paper preset + the two changes): policies/tuned_s2024
#   no_reward_scale = experiments/ablation/no_reward_scale.yaml on the fast preset
#   no_action_std   = experiments/ablation/no_action_std.yaml on the fast preset
#   value_coef      = experiments/ablation/value_coef.yaml: reward x0.1 but vf_coef 100 (the
#                     value gradient of no_reward_scale), on the fast preset
#   all three       = experiments/curriculum/base.yaml (fixed arm): policies/fast_tuned_s2024
# Each is evaluated deterministically on levels/main, gen1, gen2 over 10 sets x 100 episodes
# (seed 0). Resumable: finished runs and evaluations are skipped, interrupted runs resumed.
# Usage: [SEED=2025] bash experiments/ablation/run.sh [NAME ...]
#   (NAME: no_reward_scale, no_action_std, value_coef; default: the first two, seed 2024)
set -euo pipefail
cd "$(dirname "$0")/../.."
PN=.venv/bin/passnav
NAMES=("${@:-no_reward_scale no_action_std}")
SEED=${SEED:-2024}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}  # side by side with other runs: see docs/training.md
evaluate() {  # POLICY OUT
  [ -f "$2.json" ] || $PN eval --policy "$1" --levels levels/main --levels levels/gen1 \
      --levels levels/gen2 --sets 10 --episodes 100 --seed 0 --workers 2 --out "$2"
}
for name in ${NAMES[*]}; do
  out=runs/ablation_${name}_s${SEED}
  if [ ! -f "$out/checkpoints/final.pt" ]; then
    if [ -f "$out/checkpoints/last.pt" ]; then $PN train --out "$out" --resume --no-progress
    else $PN train --preset fast --config "experiments/ablation/$name.yaml" --seed "$SEED" \
        --levels levels/main --out "$out" --no-progress; fi
  fi
  evaluate "$out/checkpoints/final.pt" "$out/eval_10x100"
done
# the full configuration, shipped (its 1 x 100 evaluation is in the curriculum experiment)
[ "$SEED" != 2024 ] || evaluate policies/fast_tuned_s2024/policy.pt policies/fast_tuned_s2024/eval_10x100
