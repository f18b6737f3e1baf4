run:
  seed: 2024
  total_timesteps: 300000
  torch_threads: 1
  device: cpu
  precision: bf16
  n_envs: 1
  init: null
  snapshots: []
dagger:
  steps_per_round: 5000
  beta_start: 1.0
  beta_decay: 0.5
  epochs: 4
  max_updates_per_round: 300
  batch_size: 256
  learning_rate: 0.0003
  loss: mse
  max_dataset_mb: 2048.0
  train_levels: 900
  val_every: 15
  val_levels: 100
  augment:
  - flip
  mixture: uniform
  lazy_corridors: false
  teacher:
    closing_time: 1.5
    lookahead: blend
    angle_gain: 2.0
    blend_distance: 1.0
    corner_margin: 0.1
  check_teacher: true
  noise_max: 0.2
  wind_max: 0.0
  wind_min: 0.0
  gust_max: 8.0
  gust_min: 0.0
  log_std_init: 0.0
  tilt_max: 0.0
levels:
- levels/main
env:
  frame_stack: 3
  obs_mode: gray
  obs_dtype: uint8
  max_steps: null
  randomize_start: true
  max_cached_levels: 1
  drone:
    model: quadrotor
    forward_speed: 0.4
    max_lateral_speed: 0.6
    max_vertical_speed: 0.6
    action_duration: 0.5
    quadrotor:
      mass: 1.0
      motor_mass: 0.055
      arm_length: 0.2275
      rotor_z: 0.025
      body_box:
      - 0.18
      - 0.11
      - 0.04
      propeller_diameter: 0.2286
      thrust_coefficient: 0.109919
      torque_coefficient: 0.040164
      max_rpm: 6396.667
      air_density: 1.225
      motor_time_constant: 0.005
      propeller_height: 0.01
      drag_coefficient: 0.325
      controller: simple_flight
      velocity_gain: 0.2
      max_tilt: 0.5711986642890533
      angle_gain: 2.5
      max_rate: 2.5
      rate_gain: 0.25
      vertical_p: 2.0
      vertical_i: 2.0
      iterm_discount: 0.9999
      firmware_period: 0.003
      min_throttle: 0.3
      drag_dead_band: 0.1
      physics_hz: 200
      contact_every: 2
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
algo: dagger
curriculum:
  kind: random
  ladder: null
  plr: null
  random:
    shape: mixed
    walls:
    - 1
    - 15
    first_wall: 3.6
    spacing:
    - 3.0
    - 6.0
    exit_gap: 0.4
    passage_size:
    - 1.05
    - 2.4
    lateral_offset:
    - -1.5
    - 1.5
    vertical_offset:
    - -0.8
    - 0.8
    max_lateral_shift: null
    max_vertical_shift: null
    wall_thickness: 0.3
    corridor_width: 6.0
    corridor_height: 4.0
    start_y:
    - -0.5
    - 0.5
    start_z:
    - 1.5
    - 2.5
    randomize_appearance: true
    textures: true
    first_shade: random
    dark_band:
    - 0.08
    - 0.36
    light_band:
    - 0.58
    - 0.9
    corridor_shade:
    - 0.4
    - 0.7
    sphere_subdivisions: 2
    seed: 0
  cache_size: 256
