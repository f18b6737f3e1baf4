# The paper's Table 2 rows on levels/main: PPO with 1-5 frame stacks, SAC, TD3, DDPG (3-frame
# stack, Stable-Baselines3 with our CNN) and PPO on depth images (the depth-sensor baseline).
#   passnav compare --config examples/configs/compare_table2.yaml --out runs/table2
# PPO rows use the paper preset (Table 1). The budget is the same for every row; the paper
# used 100k steps, which here would take ~19 min per PPO run and longer per off-policy run
# (docs/results.md states the budget actually run).
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
rows:
  - {name: PPO-1, overrides: {env.frame_stack: 1}}
  - {name: PPO-2, overrides: {env.frame_stack: 2}}
  - {name: PPO-3, overrides: {env.frame_stack: 3}}
  - {name: PPO-4, overrides: {env.frame_stack: 4}}
  - {name: PPO-5, overrides: {env.frame_stack: 5}}
  - {name: SAC, overrides: {algo: sac}}
  - {name: TD3, overrides: {algo: td3}}
  - {name: DDPG, overrides: {algo: ddpg}}
  - {name: PPO-depth, overrides: {env.obs_mode: depth}}
seeds: [2024, 2025]
steps: 100000
eval:
  levels: [levels/main]
  episodes: 100
backend: local
