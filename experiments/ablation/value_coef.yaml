# Ablation (issue 4): is it the size of the value gradient? The fixed-levels configuration of
# experiments/curriculum/base.yaml (fast preset + reward x0.1 + initial action std e^-1) with
# the value-loss coefficient raised 100x: with rewards x0.1 the value MSE is 100x smaller, so
# vf_coef 100 gives the shared CNN the value gradient of the unscaled reward (no_reward_scale).
ppo:
  log_std_init: -1.0
  vf_coef: 100.0
run: {n_envs: 2}
env:
  reward:
    scale: 0.1
