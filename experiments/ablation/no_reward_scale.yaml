# Ablation (issue 4): the fixed-levels configuration of experiments/curriculum/base.yaml
# (fast preset + reward x0.1 + initial action std e^-1) WITHOUT the reward scale (x1).
ppo:
  log_std_init: -1.0
run: {n_envs: 2}
env:
  reward:
    scale: 1.0
