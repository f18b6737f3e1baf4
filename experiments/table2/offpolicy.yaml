# Table 2 at the paper's budget (issue 18), the off-policy rows: SAC, TD3 and DDPG (SB3, the
# paper's CNN and 64-64 tanh heads, 3 frames), 100k env steps each, one seed, trained on
# levels/main, evaluated deterministically on main, gen1 and gen2 (3 sets x 100 episodes).
# Their settings were passnav.rl.baselines.OffPolicyConfig's defaults of the day, pinned
# below (issue 24 made the recipe the default: the critic trains the CNN, shifted frames, a
# step every 4): uint8 replay of the whole run (100k), a gradient step every 16 env steps,
# batch 64, one CNN shared by actor and critic and trained by the actor's loss (docs/results.md,
# "Faster trainers", says which follow the paper and which are ours). They do not learn.
#   passnav compare --config experiments/table2/offpolicy.yaml --out runs/table2_offpolicy --workers 1
preset: paper
base:
  levels: [levels/main]
  run.n_envs: 1
  offpolicy.train_freq: 16
  offpolicy.encoder: actor
  offpolicy.augment: none
  offpolicy.action_noise: 0.1
  offpolicy.action_noise_final: null
  offpolicy.ent_coef: auto
rows:
  - {name: SAC, overrides: {algo: sac}}
  - {name: TD3, overrides: {algo: td3}}
  - {name: DDPG, overrides: {algo: ddpg}}
seeds: [2024]
steps: 100000
eval:
  levels: [levels/main, levels/gen1, levels/gen2]
  episodes: 100
  sets: 3
backend: local
# each finished run's small files go to the table's folder (experiments/table2/report.yaml)
publish: docs/data/table2_100k/per_run/offpolicy_shared_cnn
