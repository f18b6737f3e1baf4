# The wide pilot's screens on the default body (issue 49), two seeds an arm, one change an arm
# against the base (experiments/wide_quad/pilot.yaml, the wide recipe on the quadrotor).
# Scored on the wide screening set (200 wide-space corridors, generator seed 4700: no training
# stream reaches it, the sphere's screens used it) and on each run's validation and own
# corridors (1 x 200, each corridor's own step limit). Never on levels/heldout_wide.
#   passnav sweep --config experiments/wide_quad/screen.yaml --out runs/wq_screen --workers 2
#   passnav report experiments/wide_quad/screen.yaml  # docs/data/wide_quad/screen/summary.*
preset: dagger_quad
config: experiments/wide_quad/pilot.yaml
seeds: [2024, 2025]
workers: 2
level_sets:
  screen_wide:
    args: [--shape, mixed, --count, "200", --seed, "4700", --walls, "1-15", --spacing, "3", "6",
           --passage-size, "1.05", "2.4", --max-lateral-shift, none, --max-vertical-shift, none,
           --first-shade, random, --dark-band, "0.08", "0.36", --light-band, "0.58", "0.9",
           --corridor-shade, "0.4", "0.7", --no-map]
# Arms (issue 49's list; one change each against base):
#   bearing  dagger.mixture bearing: a round draws a corridor with k passage-to-passage
#            bearings of 25 degrees or more 1 + 3k times as often (Level.bearings)
#   (data3, three times the data, is experiments/wide_quad/screen_data3.yaml: its own sweep,
#   one run at a time beside this one)
rows:
  - {name: base, overrides: {}}
  - {name: bearing, overrides: {dagger.mixture: bearing}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_quad/screen
report:
  title: the wide pilot's screens on the quadrotor (2 seeds; training-stream corridors and the screening set, never levels/heldout*)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
