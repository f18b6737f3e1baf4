# Screening candidate "train on the whole space": the PLR + reward x1 recipe of
# experiments/plr_reward1 (fast preset, initial action std e^-1), with PLR's generator
# covering the generator's whole space (experiments/whole_space/generator.yaml: 3-8 walls,
# 3-5 m spacing, 1.6-2.4 m passages, both shapes, random shade order, bands and corridor
# shade). One change against the control (experiments/plr_reward1 at the same budget).
# NOT the paper's Table 1.
ppo:
  log_std_init: -1.0
run: {n_envs: 2}
env:
  max_steps: 300           # 8 walls 5 m apart take about 196 actions
  reward:
    scale: 1.0
curriculum:
  kind: plr
  plr:
    generator:
      shape: mixed
      walls: [3, 8]
      spacing: [3.0, 5.0]
      passage_size: [1.6, 2.4]
      first_shade: random
      dark_band: [0.08, 0.36]
      light_band: [0.58, 0.9]
      corridor_shade: [0.4, 0.7]
