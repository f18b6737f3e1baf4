# The wide pilot's screen, arm "corridors" (issue 26): as blend.yaml, one change: 1,000
# training corridors instead of 300 (blend's students flew their own corridors at 0.85-0.97 but
# fresh ones at 0.47-0.59: too few corridors to generalise from); corridors of the wide space
# (passnav/data/curriculum/wide_space.yaml: 1-15 walls 3-6 m apart, 1.05-2.4 m cube and sphere
# passages, consecutive shifts unbounded), 100k env steps.
# Validated on 100 corridors of the same training stream at rounds 5, 10, 15, 20.
#   passnav train --preset dagger_pilot --config experiments/wide/corridors.yaml --seed 2024 --out RUN
algo: dagger
curriculum:
  kind: random
  random: {shape: mixed, walls: [1, 15], spacing: [3.0, 6.0], passage_size: [1.05, 2.4],
           max_lateral_shift: null, max_vertical_shift: null, first_shade: random,
           dark_band: [0.08, 0.36], light_band: [0.58, 0.9], corridor_shade: [0.4, 0.7]}
run: {total_timesteps: 100000, torch_threads: 1}
env: {obs_dtype: uint8}
dagger:
  steps_per_round: 5000
  epochs: 4
  max_updates_per_round: 300
  train_levels: 1000
  val_levels: 100
  val_every: 5
  teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}
  noise_max: 0.2
  wind_max: 1.0
  tilt_max: 0.1
