# The wide pilot's screen on the default body (issue 49), arm data3: three times the data on
# the base recipe (experiments/wide_quad/pilot.yaml): 300k env steps over 900 training
# corridors (60 rounds), validated every 15 rounds (on the sphere it scored 0.945 against the
# recipe's 0.89 on this screening set, at one seed: issue 38). Scored as screen.yaml; one run
# at a time (it runs beside screen.yaml's sweep).
# Scored on the wide screening set (200 wide-space corridors, generator seed 4700: no training
# stream reaches it, the sphere's screens used it) and on each run's validation and own
# corridors (1 x 200, each corridor's own step limit). Never on levels/heldout_wide.
#   passnav sweep --config experiments/wide_quad/screen_data3.yaml --out runs/wq_data3 --workers 1
#   passnav report experiments/wide_quad/screen_data3.yaml  # docs/data/wide_quad/screen_data3/summary.*
preset: dagger_quad
config: experiments/wide_quad/pilot.yaml
seeds: [2024, 2025]
workers: 1
level_sets:
  screen_wide:
    args: [--shape, mixed, --count, "200", --seed, "4700", --walls, "1-15", --spacing, "3", "6",
           --passage-size, "1.05", "2.4", --max-lateral-shift, none, --max-vertical-shift, none,
           --first-shade, random, --dark-band, "0.08", "0.36", --light-band, "0.58", "0.9",
           --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: data3, overrides: {run.total_timesteps: 300000, dagger.train_levels: 900,
                              dagger.val_every: 15}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_quad/screen_data3
report:
  title: the wide pilot's screen on the quadrotor, arm data3 (never levels/heldout*)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
