# Table 2's TD3 and DDPG rows with the off-policy recipe (issue 24): the SAC recipe's encoder
# (the critic trains the CNN, the actor reads it detached), ratio 1/4, batch 64 and 2 px
# shift, with exploration noise from 0.3 down to 0.05 over 50k steps; 3 frames, 100k env
# steps, trained on levels/main, evaluated deterministically on main (their training set),
# gen1 and gen2 (3 sets x 100 episodes each).
#   passnav compare --config experiments/table2/offpolicy_td3_ddpg.yaml --out runs/table2_offpolicy_td3_ddpg --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
rows:
  - {name: TD3, overrides: {algo: td3, offpolicy.augment: shift}}
  - {name: DDPG, overrides: {algo: ddpg, offpolicy.augment: shift}}
seeds: [2024]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/offpolicy_td3_ddpg
