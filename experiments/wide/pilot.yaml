# The wide pilot's recipe (issue 38): experiments/wide/blend.yaml (issue 26's: the dagger_pilot
# preset's DAgger on training corridors of the wide space, 100k env steps) with the two
# changes the screens kept (docs/results.md, "The wide pilot, second attempt"):
#   dagger.augment [flip]         every fit minibatch mirrors half its samples left-right,
#                                 the lateral label negated (screen2)
#   dagger.teacher.angle_gain 2   far from a wall the teacher steers by the passage's bearing,
#                                 which the camera sees, not by the metric offset (screen4)
#   passnav train --preset dagger_pilot --config experiments/wide/pilot.yaml --seed 2024 --out RUN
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
  train_levels: 300
  val_levels: 100
  val_every: 5
  augment: [flip]
  teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0, angle_gain: 2.0}
  noise_max: 0.2
  wind_max: 1.0
  tilt_max: 0.1
