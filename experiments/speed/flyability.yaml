# The teacher's flyability at speed scale K = 1, 2 and 4 (issue 39, item 2): the dagger_pilot
# teacher (closing time 1.5 s / K, the blending look-ahead at 1 m), flown blind on the sphere
# (its response time 0.15 s and max_accel 4 m/s^2 kept) and the quadrotor (AirSim's generic
# quad), on main and levels/heldout, calm and with wind gusts of 1.0 m/s^2, 3 x 100 a set.
# K multiplies the speeds and divides the action period: the same path per action, so what
# changes is the dynamics. Why the teacher fails where it does: passnav analyze speed.
#   passnav sweep --config experiments/speed/flyability.yaml --out runs/flyability --workers 1
#   passnav report experiments/speed/flyability.yaml  # docs/data/speed_scale/flyability/summary.*
rows:
  - {name: teacher, teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}}
seeds: [0]  # unused: the teacher has no seed; episode k is seeded k
eval:
  levels: []
  conditions:
    - {name: sph_k1_calm, drone: sphere, speed: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sph_k1_wind, drone: sphere, speed: 1.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sph_k2_calm, drone: sphere, speed: 2.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sph_k2_wind, drone: sphere, speed: 2.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sph_k4_calm, drone: sphere, speed: 4.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sph_k4_wind, drone: sphere, speed: 4.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: quad_k1_calm, drone: quadrotor, speed: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: quad_k1_wind, drone: quadrotor, speed: 1.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: quad_k2_calm, drone: quadrotor, speed: 2.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: quad_k2_wind, drone: quadrotor, speed: 2.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: quad_k4_calm, drone: quadrotor, speed: 4.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: quad_k4_wind, drone: quadrotor, speed: 4.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
publish: docs/data/speed_scale/flyability
report:
  title: the teacher at speed scale K (sphere and quadrotor, calm and wind 1.0), 3 x 100 a set
  tests:
    - {name: sph_k1_calm_main, eval: 'sph_k1_calm:levels/main'}
    - {name: sph_k1_calm_heldout, eval: 'sph_k1_calm:levels/heldout'}
    - {name: sph_k1_wind_main, eval: 'sph_k1_wind:levels/main'}
    - {name: sph_k1_wind_heldout, eval: 'sph_k1_wind:levels/heldout'}
    - {name: sph_k2_calm_main, eval: 'sph_k2_calm:levels/main'}
    - {name: sph_k2_calm_heldout, eval: 'sph_k2_calm:levels/heldout'}
    - {name: sph_k2_wind_main, eval: 'sph_k2_wind:levels/main'}
    - {name: sph_k2_wind_heldout, eval: 'sph_k2_wind:levels/heldout'}
    - {name: sph_k4_calm_main, eval: 'sph_k4_calm:levels/main'}
    - {name: sph_k4_calm_heldout, eval: 'sph_k4_calm:levels/heldout'}
    - {name: sph_k4_wind_main, eval: 'sph_k4_wind:levels/main'}
    - {name: sph_k4_wind_heldout, eval: 'sph_k4_wind:levels/heldout'}
    - {name: quad_k1_calm_main, eval: 'quad_k1_calm:levels/main'}
    - {name: quad_k1_calm_heldout, eval: 'quad_k1_calm:levels/heldout'}
    - {name: quad_k1_wind_main, eval: 'quad_k1_wind:levels/main'}
    - {name: quad_k1_wind_heldout, eval: 'quad_k1_wind:levels/heldout'}
    - {name: quad_k2_calm_main, eval: 'quad_k2_calm:levels/main'}
    - {name: quad_k2_calm_heldout, eval: 'quad_k2_calm:levels/heldout'}
    - {name: quad_k2_wind_main, eval: 'quad_k2_wind:levels/main'}
    - {name: quad_k2_wind_heldout, eval: 'quad_k2_wind:levels/heldout'}
    - {name: quad_k4_calm_main, eval: 'quad_k4_calm:levels/main'}
    - {name: quad_k4_calm_heldout, eval: 'quad_k4_calm:levels/heldout'}
    - {name: quad_k4_wind_main, eval: 'quad_k4_wind:levels/main'}
    - {name: quad_k4_wind_heldout, eval: 'quad_k4_wind:levels/heldout'}
