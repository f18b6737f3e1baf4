# Table 2's TD3 and DDPG rows with the off-policy recipe and the actor's pre-tanh penalty
# (issue 24): as offpolicy_td3_ddpg.yaml, one change: offpolicy.actor_preact_penalty 0.1,
# which the 30k screen showed keeps the actor off its +-1 bounds (saturation 0.44 -> 0.009
# for TD3, <= 0.017 for DDPG; docs/data/offpolicy_screen/{td3,ddpg}_preact). Ratio 1/4,
# batch 64, 2 px shift, noise 0.3 -> 0.05 over 50k steps. About 70 min a row on one core
# here, the rows one after the other.
#   bash scripts/frozen_run.sh table2_offpolicy_td3_ddpg_preact passnav compare \
#     --config experiments/table2/offpolicy_td3_ddpg_preact.yaml \
#     --out runs/table2_offpolicy_td3_ddpg_preact --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
rows:
  - {name: TD3_preact, overrides: {algo: td3, offpolicy.augment: shift, offpolicy.actor_preact_penalty: 0.1}}
  - {name: DDPG_preact, overrides: {algo: ddpg, offpolicy.augment: shift, offpolicy.actor_preact_penalty: 0.1}}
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
