# Table 2 at the paper's budget (issue 18), the paper preset's rows: PPO (Table 1) with 1-5
# frame stacks and PPO on depth, 100k env steps each, one seed, trained on levels/main,
# evaluated deterministically on main, gen1 and gen2 (3 sets x 100 episodes each).
#   passnav compare --config experiments/table2/paper.yaml --out runs/table2_paper --workers 1
# Rows run in this order, so the paper's main claims (3 frames, 1 frame) come first.
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
rows:
  - {name: PPO-3, overrides: {env.frame_stack: 3}}
  - {name: PPO-1, overrides: {env.frame_stack: 1}}
  - {name: PPO-2, overrides: {env.frame_stack: 2}}
  - {name: PPO-5, overrides: {env.frame_stack: 5}}
  - {name: PPO-4, overrides: {env.frame_stack: 4}}
  - {name: PPO-depth, overrides: {env.obs_mode: depth}}
seeds: [2024]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/paper
