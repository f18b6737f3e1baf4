# The teacher on the quadrotor (issue 34): the dagger_pilot preset's privileged scripted
# teacher (closing time 1.5 s, the blending look-ahead at 1 m), flown blind on the quadrotor
# (AirSim's generic quad, passnav.sim.quadrotor) on the pilots' episodes: 3 x 100 on main,
# gen1, gen2 and the held-out suite, calm and with wind gusts of 1.0 m/s^2 (a force on the
# body). The sphere beside it, with the same wind (its calm row is experiments/dagger/
# teacher.yaml's, committed in docs/data/teachers).
#   passnav sweep --config experiments/quadrotor/teacher.yaml --out runs/quad_teacher
rows:
  - {name: teacher, teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}}
seeds: [0]  # unused: the teacher has no seed; episode k is seeded k
eval:
  levels: []
  conditions:
    - {name: quad_calm, drone: quadrotor, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
    - {name: quad_wind, drone: quadrotor, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
    - {name: sphere_wind, drone: sphere, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
publish: docs/data/quadrotor/teacher
report:
  title: The dagger_pilot teacher on the quadrotor (and the sphere in wind), 3 x 100 a set
  tests:
    - {name: quad_main, eval: 'quad_calm:levels/main'}
    - {name: quad_gen1, eval: 'quad_calm:levels/gen1'}
    - {name: quad_gen2, eval: 'quad_calm:levels/gen2'}
    - {name: quad_heldout, eval: 'quad_calm:levels/heldout'}
    - {name: quad_wind_main, eval: 'quad_wind:levels/main'}
    - {name: quad_wind_gen1, eval: 'quad_wind:levels/gen1'}
    - {name: quad_wind_gen2, eval: 'quad_wind:levels/gen2'}
    - {name: quad_wind_heldout, eval: 'quad_wind:levels/heldout'}
    - {name: sphere_wind_main, eval: 'sphere_wind:levels/main'}
    - {name: sphere_wind_gen1, eval: 'sphere_wind:levels/gen1'}
    - {name: sphere_wind_gen2, eval: 'sphere_wind:levels/gen2'}
    - {name: sphere_wind_heldout, eval: 'sphere_wind:levels/heldout'}
