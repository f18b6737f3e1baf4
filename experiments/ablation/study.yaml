# The ablation (issue 4): the best configuration on the paper's protocol (fast preset + reward
# x0.1 + initial action std e^-1, trained on levels/main, seed 2024) with one change undone at
# a time:
#   no_reward_scale  fast preset + action std e^-1 (reward x1)
#   no_action_std    fast preset + reward x0.1 (action std e^0)
#   value_coef       reward x0.1 with vf_coef 100: the value gradient of no_reward_scale
# (no_fast is examples/configs/tuned.yaml, shipped as policies/tuned_s2024; all three together
# is experiments/curriculum/base.yaml, shipped as policies/fast_tuned_s2024.) Each is evaluated
# deterministically on levels/main, gen1, gen2 over 10 sets x 100 episodes (seed 0).
#   passnav sweep --config experiments/ablation/study.yaml --out runs/ablation --workers 1
#   passnav sweep ... with seeds: [2025] (the second seed of no_reward_scale)
#   passnav report experiments/ablation/report.yaml   # the table: docs/data/ablation/summary.*
# Resumable: finished runs and evaluations are skipped, interrupted runs resume.
preset: fast
base:
  levels: [levels/main]
  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
rows:
  - {name: no_reward_scale, config: experiments/ablation/no_reward_scale.yaml}
  - {name: no_action_std, config: experiments/ablation/no_action_std.yaml}
  - {name: value_coef, config: experiments/ablation/value_coef.yaml}
seeds: [2024]
workers: 1
eval:
  levels: []
  conditions:
    - {name: 10x100, levels: [levels/main, levels/gen1, levels/gen2], sets: 10, episodes: 100}
publish: docs/data/ablation
