# The quadrotor pilot (issue 35): the dagger_pilot preset exactly as a user trains it
# (`passnav train --curriculum --drone quadrotor`: DAgger from the scripted teacher on random
# corridors, 80k env steps, the teacher checked on every training corridor with wind 1.0),
# on the quadrotor (AirSim's generic quad, passnav.sim.quadrotor), three seeds. Camera tilt
# has no meaning on a body whose camera tilts with it: dagger.tilt_max is 0 (the runner
# would set it so, with a notice). Each final pilot, evaluated deterministically on its own
# body (3 x 100 a set):
#   main, gen1, gen2 and levels/heldout, calm; levels/heldout and main with wind gusts of
#   1.0 m/s^2; main at 15 % image noise; and, for the cross table, on the sphere.
# The shipped seed is picked on the runs' own validation corridors (passnav ship),
# never on levels/heldout.
#   passnav sweep --config experiments/quadrotor/pilot.yaml --out runs/quad_pilot --workers 2
#   passnav report experiments/quadrotor/pilot.yaml  # docs/data/quadrotor/pilot/summary.*
preset: dagger_pilot
base:
  env.drone.model: quadrotor
  dagger.tilt_max: 0.0
seeds: [2024, 2025, 2026]
run_name: "s{seed}"
workers: 2
eval:
  levels: []
  conditions:
    - {name: 3x100, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
    - {name: wind_3x100, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: noise_0.15_3x100, noise: 0.15, sets: 3, episodes: 100, levels: [levels/main]}
    - {name: sphere_calm, drone: sphere, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sphere_wind, drone: sphere, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
publish: docs/data/quadrotor/pilot
report:
  title: the quadrotor pilot (DAgger on the quadrotor, 3 x 100 a set)
  tests:  # the issue's bars (minimum over seeds)
    - {name: main, eval: "3x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "3x100:levels/gen1", bar: 0.99}
    - {name: gen2, eval: "3x100:levels/gen2", bar: 0.99}
    - {name: heldout, eval: "3x100:levels/heldout", bar: 0.97}
    - {name: noise_0.15, eval: "noise_0.15_3x100:levels/main", bar: 0.96, label: "main, noise 0.15"}
    - {name: heldout_wind, eval: "wind_3x100:levels/heldout", bar: 0.95, label: "heldout\nwind 1.0"}
    - {name: main_wind, eval: "wind_3x100:levels/main", label: "main\nwind 1.0"}
  weak_corridors: [main, gen1, gen2, heldout]
  breakdown: heldout
  eval_title: "validation: 20 training-stream corridors"
