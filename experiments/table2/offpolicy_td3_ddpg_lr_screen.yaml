# Issue 36, item 3: TD3 and DDPG at SB3's default learning rate, 1e-3 (the recipe's is 3e-4),
# 30k steps, seed 2024: the committed 30k screens docs/data/offpolicy_screen/{td3,ddpg}_preact
# (ratio 1/4, batch 64, 2 px shift, noise 0.3 -> 0.05, pre-tanh penalty 0.1) with
# offpolicy.learning_rate 1e-3 and the heads the SAC screen kept, SB3's (offpolicy.heads: sb3,
# 400-300 ReLU for TD3 and DDPG): two changes from the committed points, the issue's "with
# the same heads decision". Compared by the pooled 20-30k
# window of metrics.csv; the 3 x 100 deterministic evaluations are the sweep's. The rows one
# after the other, about 15-20 min each on one core here.
#   bash scripts/frozen_run.sh td3_ddpg_lr_screen passnav compare \
#     --config experiments/table2/offpolicy_td3_ddpg_lr_screen.yaml \
#     --out runs/td3_ddpg_lr_screen --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
  run.torch_threads: 1
rows:
  - {name: TD3_preact_lr1e3, overrides: {algo: td3, offpolicy.augment: shift, offpolicy.actor_preact_penalty: 0.1, offpolicy.learning_rate: 1.0e-3, offpolicy.heads: sb3}}
  - {name: DDPG_preact_lr1e3, overrides: {algo: ddpg, offpolicy.augment: shift, offpolicy.actor_preact_penalty: 0.1, offpolicy.learning_rate: 1.0e-3, offpolicy.heads: sb3}}
seeds: [2024]
steps: 30000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
publish: docs/data/offpolicy_screen
publish_summary: false  # the screen folder holds runs of several screens
