# The quadrotor pilot's third screen (issue 35), after screen.yaml and screen2.yaml: no change
# of its data (wind, amount, corridors) moved the fresh corridors in wind. The diagnosis's
# next suspect is what the student can see of a drift: a gust lasts 1 s, two decisions, and
# the stack shows 1 s of motion (3 frames, 0.5 s apart). One change against the same control
# (screen.yaml's control_s2024, seed 2024):
#   stack_5: five frames (2 s of motion) instead of three.
# Scored on the same screening set (generator seed 4500, never levels/heldout).
#   passnav sweep --config experiments/quadrotor/screen3.yaml --out runs/quad_screen3 --workers 1
#   passnav report experiments/quadrotor/screen3.yaml  # docs/data/quadrotor/screen3/summary.*
preset: dagger_quad
seeds: [2024]
workers: 1
level_sets:
  screen_s4500:
    args: [--shape, mixed, --count, "100", --seed, "4500", --walls, "3-8", --spacing, "3", "5",
           --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
           --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: stack_5, overrides: {env.frame_stack: 5}}
eval:
  levels: []
  conditions:
    - {name: screen_wind, wind: 1.0, sets: 3, episodes: 100,
       levels: ["{sweep}/levels/screen_s4500"]}
    - {name: screen_calm, sets: 1, episodes: 100, levels: ["{sweep}/levels/screen_s4500"]}
    - {name: own_wind, wind: 1.0, sets: 1, episodes: 100, levels: ["{run}/levels/train"]}
publish: docs/data/quadrotor/screen3
report:
  title: the quadrotor pilot's third screen (seed 2024; the screening set, never levels/heldout)
  training: true
  tests:
    - {name: screen_wind, eval: "screen_wind:{sweep}/levels/screen_s4500", label: "screen\nwind 1.0"}
    - {name: screen_calm, eval: "screen_calm:{sweep}/levels/screen_s4500", label: "screen\ncalm"}
    - {name: own_wind, eval: "own_wind:{run}/levels/train", label: "own corridors\nwind 1.0"}
