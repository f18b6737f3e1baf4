# Issue 36, item 2: SAC at ratio 1 (one gradient step of 64 per env step, 100k gradient
# steps in 100k env steps; update work 64 samples per env step). As offpolicy_sac_ratio2.yaml
# with two changes: offpolicy.train_freq 1, and SB3's 256-256 ReLU heads (offpolicy.heads:
# sb3), which the heads screen kept over the paper's 64-64 tanh at ratio 1/2
# (offpolicy_sac_heads_screen.yaml; docs/results.md, Table 2's baselines). Snapshots after
# rows 15 and 24 (30,720 and 49,152 env steps; a row is 2,048 steps): at row 24 it has done
# about as many gradient steps (48k) as the ratio-1/2 run at 100k (49.5k), on half the data,
# and the sweep evaluates that snapshot too (at50k): updates or data, which limits learning.
# About 2.5-3 h on one core here. Resumable: after a stop the same line continues from the
# last checkpoint (every 10k steps).
#   bash scripts/frozen_run.sh sac_ratio1 passnav compare \
#     --config experiments/table2/offpolicy_sac_ratio1.yaml --out runs/sac_ratio1 --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
  run.torch_threads: 1
  run.snapshots: [15, 24]
rows:
  - {name: SAC_ratio1_sb3heads, overrides: {algo: sac, offpolicy.augment: shift, offpolicy.train_freq: 1, offpolicy.heads: sb3}}
seeds: [2024]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
  conditions:
    - {name: at50k, levels: [levels/main, levels/gen1, levels/gen2], episodes: 100, sets: 3,
       checkpoint: update_0024}
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/offpolicy
publish_summary: false  # several sweeps publish their runs to per_run/offpolicy
