# Screening candidate "wall_range": the control (experiments/plr_reward1/config.yaml: PLR over
# generated corridors, fast preset, action std e^-1, reward x1) with ONE change: PLR's
# generator draws 3 to 8 walls per corridor (instead of 5), so the first and last walls no
# longer always share a shade band (the cue the control's held-out failures point at).
# The step limit follows each corridor's length. NOT the paper's Table 1.
ppo:
  log_std_init: -1.0
run: {n_envs: 2}
env:
  reward:
    scale: 1.0
curriculum:
  kind: plr
  plr:
    generator:
      shape: mixed
      walls: [3, 8]
