run:
  seed: 2024
  total_timesteps: 100000
  torch_threads: 1
  device: cpu
  snapshots:
  - 15
  - 24
offpolicy:
  learning_rate: 0.0003
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 64
  tau: 0.005
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  encoder: critic
  ent_coef: auto_0.1
  n_step: 1
  action_noise: 0.3
  action_noise_final: 0.05
  action_noise_decay_steps: 50000
  augment: shift
  shift_pad: 2
  heads: sb3
  actor_preact_penalty: 0.0
  checkpoint_every: 10000
  steps_per_row: 2048
levels:
- levels/main
n_envs: 1
env:
  frame_stack: 3
  obs_mode: gray
  obs_dtype: uint8
  max_steps: null
  randomize_start: true
  max_cached_levels: 1
  drone:
    radius: 0.25
    mass: 0.5
    forward_speed: 0.4
    max_lateral_speed: 0.6
    max_vertical_speed: 0.6
    response_time: 0.15
    max_accel: 4.0
    physics_hz: 40
    response: exact
    action_duration: 0.5
  camera:
    width: 50
    height: 50
    fov: 90.0
    near: 0.05
    far: 30.0
    depth_range: 10.0
  reward:
    pass_reward_start: 10.0
    pass_reward_end: 20.0
    cube_size: 2.0
    inside_scale: 0.5
    inside_cap: 6.0
    delta_floor: 0.05
    outside_scale: 1.0
    exit_reward: 100.0
    collision_penalty: -50.0
    scale: 1.0
  noise:
    strength: 0.0
    max_shift: 0.5
    blob_probability: 0.2
  disturbances:
    wind_accel: 0.0
    gust_probability: 0.2
    gust_duration: 1.0
    camera_tilt_gain: 0.0
    max_tilt: 0.35
eval_every_updates: 5
eval_episodes: 10
checkpoint_every_updates: 1
algo: sac
init: null
curriculum:
  kind: none
  ladder: null
  plr: null
  random: null
  cache_size: 256
