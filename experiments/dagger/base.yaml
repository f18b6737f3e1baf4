# DAgger screen, the base arm: the scripted teacher with the soft gain (closing time 1.5 s),
# 16 rounds of 5,000 env steps (80k), 4 epochs a round capped at 400 gradient steps; per
# episode image noise U(0, 0.2), wind U(0, 1.0) m/s^2 and camera tilt U(0, 0.1) rad per m/s^2;
# 300 training corridors of the whole space (training seed stream), 20 validation corridors.
# (The screen's runs of 2026-12-15 were started before the corridors' generator moved from
# dagger.generator to curriculum.random: the same values, the same seed stream.)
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
  teacher: {closing_time: 1.5, lookahead: next}
  noise_max: 0.2
  wind_max: 1.0
  tilt_max: 0.1
