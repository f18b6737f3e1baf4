# The wide pilot on the default body (issue 49): the wide recipe (experiments/wide/pilot.yaml,
# issue 38: flip + the teacher's bearing law, 100k env steps over 300 corridors of the wide
# space) on the quadrotor's preset (dagger_quad: its own camera, no tilt stand-in, gusts as air
# speed up to 8 m/s drawn per episode, the fit in bf16). What differs from the sphere's recipe
# is only what the body asks: tilt_max 0 and wind_max 0 (the quadrotor's wind is gust_max).
#   passnav train --preset dagger_quad --config experiments/wide_quad/pilot.yaml --seed 2024 --out RUN
algo: dagger
curriculum:
  kind: random
  random: {shape: mixed, walls: [1, 15], spacing: [3.0, 6.0], passage_size: [1.05, 2.4],
           max_lateral_shift: null, max_vertical_shift: null, first_shade: random,
           dark_band: [0.08, 0.36], light_band: [0.58, 0.9], corridor_shade: [0.4, 0.7]}
run: {total_timesteps: 100000, torch_threads: 1}
dagger:
  steps_per_round: 5000
  epochs: 4
  max_updates_per_round: 300
  train_levels: 300
  val_levels: 100
  val_every: 5
  augment: [flip]
  teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0, angle_gain: 2.0}
  noise_max: 0.2
  wind_max: 0.0
  tilt_max: 0.0
  gust_max: 8.0
