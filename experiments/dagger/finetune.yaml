# PPO fine-tuning of a DAgger student (phase 3), 20k env steps on top of the student's 80k,
# so 100k in all: the fast PPO settings on a new random corridor of the whole space every
# episode (training seed stream), reward x 1, action std e^-1.5 around the student's mean, two
# updates of critic warm-up (the student has no critic), then an anchor to the student's mean
# that decays to 0 over 8 updates. The student comes from --init.
run:
  total_timesteps: 20000
  torch_threads: 1
  n_envs: 1
ppo:
  learning_rate: 0.0003
  n_epochs: 10
  log_std_init: -1.5
  critic_warmup_updates: 2
  anchor_coef: 1.0
  anchor_decay_updates: 8
eval_every_updates: 0
env:
  obs_dtype: uint8
  reward: {scale: 1.0}
curriculum:
  kind: random
  random:
    shape: mixed
    walls: [3, 8]
    spacing: [3.0, 5.0]
    passage_size: [1.6, 2.4]
    first_shade: random
    dark_band: [0.08, 0.36]
    light_band: [0.58, 0.9]
    corridor_shade: [0.4, 0.7]
