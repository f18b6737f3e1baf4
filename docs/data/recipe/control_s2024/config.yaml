ppo:
  seed: 2024
  learning_rate: 0.0003
  n_steps: 2048
  batch_size: 128
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.7
  max_grad_norm: 0.5
  clip_start: 0.3
  clip_end: 0.05
  ent_coef: 0.0
  vf_coef: 1.0
  total_timesteps: 200000
  norm_adv: true
  adam_eps: 1.0e-05
  log_std_init: -1.0
  torch_threads: null
levels:
- levels/main
n_envs: 2
env:
  reward:
    scale: 1.0
eval_every_updates: 5
eval_episodes: 10
checkpoint_every_updates: 1
algo: ppo
offpolicy:
  learning_rate: 0.0003
  buffer_size: 20000
  learning_starts: 1000
  batch_size: 64
  tau: 0.005
  gamma: 0.99
  train_freq: 4
  gradient_steps: 1
  action_noise: 0.1
  checkpoint_every: 10000
curriculum:
  kind: plr
  ladder: null
  plr:
    buffer_size: 64
    replay_probability: 0.5
    temperature: 0.1
    staleness_coef: 0.1
    score: abs_gae
    seed: 0
    generator:
      shape: mixed
  random: null
  cache_size: 256
