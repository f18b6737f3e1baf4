# Table 2's SAC row with the off-policy recipe at ratio 1/2 (issue 24): as offpolicy_sac.yaml,
# one change: a gradient step every 2 env steps (train_freq 2, 50k gradient steps in 100k),
# the screen's best setting (docs/results.md, "Off-policy baselines that learn"). About 95 min
# a run on one core here.
#   bash scripts/frozen_run.sh table2_offpolicy_sac_ratio2 passnav compare \
#     --config experiments/table2/offpolicy_sac_ratio2.yaml --out runs/table2_offpolicy_sac_ratio2 \
#     --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
rows:
  - {name: SAC_ratio2, overrides: {algo: sac, offpolicy.augment: shift, offpolicy.train_freq: 2}}
seeds: [2024]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/offpolicy
publish_summary: false  # three sweeps publish their runs to per_run/offpolicy
