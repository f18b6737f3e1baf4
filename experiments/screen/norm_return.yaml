# Screening candidate "norm_return": the control (experiments/plr_reward1/config.yaml: PLR over
# generated corridors, fast preset, action std e^-1, reward x1) with ONE change:
# ppo.norm_return: true (see passnav/rl/ppo.py PPOConfig). NOT the paper's Table 1.
ppo:
  log_std_init: -1.0
  norm_return: true
run: {n_envs: 2}
env:
  reward:
    scale: 1.0
curriculum:
  kind: plr
