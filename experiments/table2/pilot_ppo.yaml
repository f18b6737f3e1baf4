# Table 2 at the paper's budget (issue 18), the PPO recipe's rows: the ppo_plr preset (was pilot_ppo; PPO
# from pixels and reward with PLR over generated 5-wall corridors, the `fast` PPO settings,
# initial action std e^-1, reward x 1, 2 envs) with 1-5 frame stacks, 100k env steps each
# (the preset's own budget is 200k), seeds 2024 and 2025, evaluated deterministically on
# main, gen1 and gen2 (3 sets x 100 episodes each; never trained on).
#   passnav compare --config experiments/table2/pilot_ppo.yaml --out runs/table2_pilot_ppo --workers 1
preset: ppo_plr
rows:
  - {name: PPO-3, overrides: {env.frame_stack: 3}}
  - {name: PPO-1, overrides: {env.frame_stack: 1}}
  - {name: PPO-2, overrides: {env.frame_stack: 2}}
  - {name: PPO-5, overrides: {env.frame_stack: 5}}
  - {name: PPO-4, overrides: {env.frame_stack: 4}}
seeds: [2024, 2025]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/pilot_ppo
