# The quadrotor pilot's screen (issue 35): the dagger_quad recipe (experiments/quadrotor/
# pilot.yaml) meets every bar on 2 seeds but wind 1.0 on levels/heldout (0.857 / 0.870 against
# 0.95). Its diagnosis (docs/history.md): in wind it flies 0.937 of its own training
# corridors and 0.857 of fresh ones; every failure is lateral (the passage's rim ahead, or
# the exit edge of the wall just flown through, with the body's 0.28 m reach), its centring
# at a passage in wind barely better than the zero-shot sphere pilot's (median lateral offset
# 0.136 m against 0.149 m; 0.036 m calm). It learns little of the drift its P-only velocity
# loop leaves in a gust, from training episodes whose wind peak is drawn from U(0, 1.0) (a
# gust's own strength from U(0.3, 1.0) of that): strong gusts are rare in its data.
# One change at a time against the control (seed 2024, the pilot study's run continued
# as is), scored on a screening set: 100 corridors of the held-out suite's space from
# generator seed 4500 (levels/heldout is seed 4000; no training stream can produce either),
# never on levels/heldout:
#   wind_full: every training episode at the evaluation's wind peak (dagger.wind_min 1.0);
#   steps_160k: twice the data (32 rounds of 5,000 steps).
#   passnav sweep --config experiments/quadrotor/screen.yaml --out runs/quad_screen --workers 2
#   passnav report experiments/quadrotor/screen.yaml  # docs/data/quadrotor/screen/summary.*
preset: dagger_quad
seeds: [2024]
workers: 2
level_sets:
  screen_s4500:
    args: [--shape, mixed, --count, "100", --seed, "4500", --walls, "3-8", --spacing, "3", "5",
           --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
           --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: control, continues: "runs/quad_pilot/runs/s{seed}"}
  - {name: wind_full, overrides: {dagger.wind_min: 1.0}}
  - {name: steps_160k, overrides: {run.total_timesteps: 160000}}
eval:
  levels: []
  conditions:
    - {name: screen_wind, wind: 1.0, sets: 3, episodes: 100,
       levels: ["{sweep}/levels/screen_s4500"]}
    - {name: screen_calm, sets: 1, episodes: 100, levels: ["{sweep}/levels/screen_s4500"]}
    - {name: own_wind, wind: 1.0, sets: 1, episodes: 100, levels: ["{run}/levels/train"]}
publish: docs/data/quadrotor/screen
report:
  title: the quadrotor pilot's screen (seed 2024; the screening set, never levels/heldout)
  training: true
  tests:
    - {name: screen_wind, eval: "screen_wind:{sweep}/levels/screen_s4500", label: "screen\nwind 1.0"}
    - {name: screen_calm, eval: "screen_calm:{sweep}/levels/screen_s4500", label: "screen\ncalm"}
    - {name: own_wind, eval: "own_wind:{run}/levels/train", label: "own corridors\nwind 1.0"}
