run:
  seed: 2024
  total_timesteps: 100000
  torch_threads: 1
  device: cpu
  precision: bf16
  n_envs: 1
  init: null
  snapshots: []
ppo:
  learning_rate: 7.0e-05
  n_steps: 2048
  batch_size: 128
  n_epochs: 30
  gamma: 0.99
  gae_lambda: 0.7
  max_grad_norm: 0.5
  clip_start: 0.3
  clip_end: 0.05
  ent_coef: 0.0
  vf_coef: 1.0
  norm_adv: true
  adam_eps: 1.0e-05
  log_std_init: 0.0
  rollout_engine: torch
  separate_critic: false
  drac_coef: 0.0
  norm_return: false
  critic_warmup_updates: 0
  anchor_coef: 0.0
  anchor_decay_updates: 20
levels:
- levels/main
env:
  frame_stack: 3
  obs_mode: gray
  obs_dtype: float32
  max_steps: null
  randomize_start: true
  max_cached_levels: 1
  drone:
    model: sphere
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
    gust_speed: 0.0
    gust_probability: 0.2
    gust_duration: 1.0
    camera_tilt_gain: 0.0
    max_tilt: 0.35
eval_every_updates: 5
eval_episodes: 10
checkpoint_every_updates: 1
algo: ppo
curriculum:
  kind: none
  ladder: null
  plr: null
  random: null
  cache_size: 256
