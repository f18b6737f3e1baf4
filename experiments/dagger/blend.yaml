# DAgger screen, one change against base.yaml: the teacher blends its target from the passed
# passage to the next once the drone has cleared the slab (lookahead blend, over 1 m).
algo: dagger
curriculum: {kind: random}
n_envs: 1
ppo: {total_timesteps: 80000, torch_threads: 1}
env: {obs_dtype: uint8}
dagger:
  steps_per_round: 5000
  epochs: 4
  max_updates_per_round: 400
  teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}
  noise_max: 0.2
  wind_max: 1.0
  tilt_max: 0.1
