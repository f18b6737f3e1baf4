# The quadrotor pilot's second screen (issue 35), after the first (screen.yaml): with every
# training episode at the evaluation's wind peak the student flies 0.97 of its own training
# corridors in wind but still 0.873 of the screening set's (control: 0.93 / 0.88): the wind
# failures are a gap between its own corridors and fresh ones, not a lack of wind in its
# data. One change against the same control (screen.yaml's control_s2024, seed 2024):
#   corridors_1000: 1,000 training corridors of the stream instead of 300, each written and
#   checked by the teacher when first drawn (dagger.lazy_corridors; about 500 are drawn);
# and that change on top of the first screen's wind_full (dagger.wind_min 1.0):
#   corridors_1000_wind_full.
# Scored on the same screening set (generator seed 4500, never levels/heldout).
#   passnav sweep --config experiments/quadrotor/screen2.yaml --out runs/quad_screen2 --workers 2
#   passnav report experiments/quadrotor/screen2.yaml  # docs/data/quadrotor/screen2/summary.*
preset: dagger_quad
seeds: [2024]
workers: 2
level_sets:
  screen_s4500:
    args: [--shape, mixed, --count, "100", --seed, "4500", --walls, "3-8", --spacing, "3", "5",
           --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
           --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: corridors_1000, overrides: {dagger.train_levels: 1000, dagger.lazy_corridors: true}}
  - name: corridors_1000_wind_full
    overrides: {dagger.train_levels: 1000, dagger.lazy_corridors: true, dagger.wind_min: 1.0}
eval:
  levels: []
  conditions:
    - {name: screen_wind, wind: 1.0, sets: 3, episodes: 100,
       levels: ["{sweep}/levels/screen_s4500"]}
    - {name: screen_calm, sets: 1, episodes: 100, levels: ["{sweep}/levels/screen_s4500"]}
    - {name: own_wind, wind: 1.0, sets: 1, episodes: 100, levels: ["{run}/levels/train"]}
publish: docs/data/quadrotor/screen2
report:
  title: the quadrotor pilot's second screen (seed 2024; the screening set, never levels/heldout)
  training: true
  tests:
    - {name: screen_wind, eval: "screen_wind:{sweep}/levels/screen_s4500", label: "screen\nwind 1.0"}
    - {name: screen_calm, eval: "screen_calm:{sweep}/levels/screen_s4500", label: "screen\ncalm"}
    - {name: own_wind, eval: "own_wind:{run}/levels/train", label: "own corridors\nwind 1.0"}
