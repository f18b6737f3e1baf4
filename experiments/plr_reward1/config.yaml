# Issue 4: the two best findings together. PLR over generated corridors (the curriculum
# experiment's best arm on held-out corridors) with the reward left at x1 (the ablation's best
# fixed-level configuration: fast preset + initial action std e^-1, no reward scale), trained
# 200k steps from scratch. NOT the paper's Table 1: see docs/results.md.
run:
  total_timesteps: 200000
  n_envs: 2
ppo:
  log_std_init: -1.0
env:
  reward:
    scale: 1.0
curriculum:
  kind: plr
