# The wide pilot's screen on the default body (issue 49), arm focus: a longer fit at the
# large-bearing states only, on the base recipe (experiments/wide_quad/pilot.yaml): after
# each round's fit (at most 300 steps), up to 150 more gradient steps on minibatches of the
# aggregate's states whose transition bearing is 25 degrees or more, at most 4 passes over
# them (dagger.focus_updates 150, dagger.focus_bearing 25; a state's bearing is its
# transition's, read at the previous slab's exit as passnav analyze bearings reads it).
# Scored as screen.yaml; its own sweep, beside screen.yaml's and screen_data3.yaml's.
# Scored on the wide screening set (200 wide-space corridors, generator seed 4700: no training
# stream reaches it, the sphere's screens used it) and on each run's validation and own
# corridors (1 x 200, each corridor's own step limit). Never on levels/heldout_wide.
#   passnav sweep --config experiments/wide_quad/screen_focus.yaml --out runs/wq_focus --workers 2
#   passnav report experiments/wide_quad/screen_focus.yaml  # docs/data/wide_quad/screen_focus/summary.*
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
rows:
  - {name: focus, overrides: {dagger.focus_updates: 150, dagger.focus_bearing: 25.0}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_quad/screen_focus
report:
  title: the wide pilot's screen on the quadrotor, arm focus (2 seeds; never levels/heldout*)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
