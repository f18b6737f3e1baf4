# Issue 36, item 1: the heads screen. SAC at ratio 1/2 with the off-policy recipe, 30k steps,
# seed 2024: the committed ratio-1/2 screen (docs/data/offpolicy_screen/sac_ratio2, the paper's
# 64-64 tanh heads) with one change each, offpolicy.heads (passnav.rl.baselines.HEADS):
# "sb3" (SB3's SAC default, 256-256 ReLU) and "drq" (a 50-d Linear + LayerNorm + tanh trunk
# after the CNN, 1024-1024 ReLU heads). Compared by the pooled 20-30k window of metrics.csv;
# the 3 x 100 deterministic evaluations are the sweep's. The two rows one after the other on
# one core, about 15 min each here.
#   bash scripts/frozen_run.sh sac_heads_screen passnav compare \
#     --config experiments/table2/offpolicy_sac_heads_screen.yaml --out runs/sac_heads_screen \
#     --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
  run.torch_threads: 1
rows:
  - {name: SAC_ratio2_sb3heads, overrides: {algo: sac, offpolicy.augment: shift, offpolicy.train_freq: 2, offpolicy.heads: sb3}}
  - {name: SAC_ratio2_drqheads, overrides: {algo: sac, offpolicy.augment: shift, offpolicy.train_freq: 2, offpolicy.heads: drq}}
seeds: [2024]
steps: 30000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
publish: docs/data/offpolicy_screen
publish_summary: false  # the screen folder holds runs of several screens
