# Table 2's SAC row with the off-policy recipe (issue 24): the critic trains the CNN and the
# actor reads it detached, a gradient step of 64 every 4 env steps, the temperature learned
# from 0.1, and DrQ's random shift (at most 2 px, one per observation for all its frames) at
# replay sampling; 3 frames, 100k env steps, trained on levels/main, evaluated
# deterministically on main (its training set, as the paper-preset rows), gen1 and gen2
# (3 sets x 100 episodes each). The screen that chose it: docs/results.md, "Off-policy
# baselines that learn".
#   passnav compare --config experiments/table2/offpolicy_sac.yaml --out runs/table2_offpolicy_sac --workers 2
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
rows:
  - {name: SAC, overrides: {algo: sac, offpolicy.augment: shift}}
seeds: [2024, 2025]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/offpolicy
publish_summary: false  # three sweeps publish their runs to per_run/offpolicy
