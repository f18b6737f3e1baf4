# Faster learning (issue 47): Table 1's PPO run in fp32 at a second seed (2025), for the seed
# spread of experiments/faster_learning/ppo_bf16.yaml (its bf16 run and the fp32 run of seed
# 2024, experiments/table2/paper.yaml row PPO-3). Evaluated as Table 2: main, gen1, gen2, 3 x 100.
#   passnav sweep --config experiments/faster_learning/ppo_fp32_s2025.yaml --out runs/fl_ppo_fp32
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
  run.torch_threads: 1
rows:
  - {name: PPO-3-fp32}
seeds: [2025]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
publish: docs/data/faster_learning/ppo_fp32_s2025
