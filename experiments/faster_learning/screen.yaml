# Faster learning (issue 47), screen 1: the default recipe (dagger_quad) made cheaper, seed
# 2024, each row against the shipped recipe's own screen row (experiments/quadrotor_faithful/
# screen.yaml, row gusts8: 0.990 / 0.970 / 0.915 calm / 5 / 8 m/s). Rows:
#   bf16:        run.precision bf16 (the fit's forward and loss under bfloat16 autocast) and
#                dagger.val_every 4 (validation every 4th round and the last: the final
#                weights are those of every round validated); the full 80k budget
#   bf16_40k:    the same, 40k env steps (8 rounds)
#   bf16_40k_u200: the same, at most 200 gradient steps a round instead of 400
# (a fourth row, 56k steps and 300 gradient steps a round, was stopped unfinished: at about
# 9 CPU-minutes it could not meet the 5-minute bar whatever it flew)
# Decided on the screening set (200 corridors of the whole space, generator seed 4800, never
# levels/heldout) calm and in gusts of 5 and 8 m/s, and on the runs' own validation corridors.
# The rows ran two at a time on the 2-core machine: their CPU-minutes are beside another job.
#   passnav sweep --config experiments/faster_learning/screen.yaml --out runs/fl_screen --workers 2
#   passnav report experiments/faster_learning/screen.yaml
preset: dagger_quad
base:
  run.precision: bf16
  dagger.val_every: 4
rows:
  - {name: bf16}
  - {name: bf16_40k, overrides: {run.total_timesteps: 40000}}
  - {name: bf16_40k_u200, overrides: {run.total_timesteps: 40000, dagger.max_updates_per_round: 200}}
seeds: [2024]
level_sets:  # levels/heldout's options (the whole space) at another evaluation seed
  screening:
    args: [--shape, mixed, --count, "200", --seed, "4800", --walls, "3-8", --spacing, "3", "5",
           --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
           --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
eval:
  levels: []
  conditions:
    - {name: calm, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
    - {name: gust5, gust: 5.0, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
    - {name: gust8, gust: 8.0, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
publish: docs/data/faster_learning/screen
report:
  title: faster learning, screen 1 (seed 2024)
  tests:
    - {name: calm, eval: 'calm:{sweep}/levels/screening'}
    - {name: gust5, eval: 'gust5:{sweep}/levels/screening'}
    - {name: gust8, eval: 'gust8:{sweep}/levels/screening'}
