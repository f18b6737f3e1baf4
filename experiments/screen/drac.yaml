# Screening candidate "drac": the control (experiments/plr_reward1/config.yaml: PLR over
# generated corridors, fast preset, action std e^-1, reward x1) with ONE change:
# ppo.drac_coef: 0.1 (DrAC's Procgen value), the policy mean's and the value's change under a
# photometric augmentation (passnav/rl/augment.py) as a loss. NOT the paper's Table 1.
ppo:
  log_std_init: -1.0
  drac_coef: 0.1
run: {n_envs: 2}
env:
  reward:
    scale: 1.0
curriculum:
  kind: plr
