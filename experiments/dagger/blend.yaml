# DAgger screen, one change against base.yaml: the teacher blends its target from the passed
# passage to the next once the drone has cleared the slab (lookahead blend, over 1 m).
algo: dagger
curriculum:  # the corridors: the generator's whole space (passnav/data/curriculum/whole_space.yaml)
  kind: random
  random: {shape: mixed, walls: [3, 8], spacing: [3.0, 5.0], passage_size: [1.6, 2.4],
           first_shade: random, dark_band: [0.08, 0.36], light_band: [0.58, 0.9],
           corridor_shade: [0.4, 0.7]}
run: {total_timesteps: 80000, torch_threads: 1, n_envs: 1}
env: {obs_dtype: uint8}
dagger:
  steps_per_round: 5000
  epochs: 4
  max_updates_per_round: 400
  teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}
  noise_max: 0.2
  wind_max: 1.0
  tilt_max: 0.1
