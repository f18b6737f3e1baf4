# Ablation (issue 4): the fixed-levels configuration of experiments/curriculum/base.yaml
# (fast preset + reward x0.1 + initial action std e^-1) WITHOUT the smaller initial action
# std (log std 0, std 1, the paper's).
ppo:
  log_std_init: 0.0
run: {n_envs: 2}
env:
  reward:
    scale: 0.1
