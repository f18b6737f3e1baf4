# Faster learning (issue 47): Table 1's PPO run (the paper preset, 3 frames, 100k steps on
# levels/main, one env) with its updates in bf16 (run.precision bf16), against the same run in
# fp32 (experiments/table2/paper.yaml, row PPO-3, seed 2024: 0.487 / 0.260 / 0.240) and the
# fp32 run at a second seed (experiments/faster_learning/ppo_fp32_s2025.yaml) for the seed
# spread. Evaluated as Table 2: main, gen1, gen2, 3 sets x 100.
#   passnav sweep --config experiments/faster_learning/ppo_bf16.yaml --out runs/fl_ppo_bf16
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
  run.torch_threads: 1
rows:
  - {name: PPO-3-bf16, overrides: {run.precision: bf16}}
seeds: [2024]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
publish: docs/data/faster_learning/ppo_bf16
