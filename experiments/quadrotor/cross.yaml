# The cross table (issue 35): the sphere pilot (policies/dagger_s2025, DAgger on the sphere)
# and the quadrotor pilots (experiments/quadrotor/pilot.yaml, DAgger on the quadrotor, per
# seed), each flown on both bodies, on levels/main and levels/heldout, calm and with wind
# gusts of 1.0 m/s^2: the same 300 deterministic episodes a column (seed 0, episodes 0-299).
# The sphere pilot's columns are experiments/quadrotor/sphere_pilot.yaml's evaluations and,
# on its own body in calm air, `passnav eval --policy policies/dagger_s2025/policy.pt --drone
# sphere --sets 3 --levels levels/main --levels levels/heldout --out
# docs/data/quadrotor/sphere_pilot/dagger_s2025_s2025/eval_sphere_calm` (the first 3 sets of
# its card's 10 x 100). How much do the dynamics matter, and could one pilot serve both?
#   passnav report experiments/quadrotor/cross.yaml   # docs/data/quadrotor/cross.*
publish: docs/data/quadrotor
report:
  title: Each pilot on each body (3 x 100 a column)
  file: cross
  tests:
    - {name: sphere_main, eval: "sphere_calm:levels/main", episodes: 300, label: "sphere\nmain"}
    - {name: sphere_heldout, eval: "sphere_calm:levels/heldout", episodes: 300,
       label: "sphere\nheldout"}
    - {name: sphere_wind_main, eval: "sphere_wind:levels/main", episodes: 300,
       label: "sphere, wind\nmain"}
    - {name: sphere_wind_heldout, eval: "sphere_wind:levels/heldout", episodes: 300,
       label: "sphere, wind\nheldout"}
    - {name: quad_main, eval: "quad_calm:levels/main", episodes: 300, label: "quad\nmain"}
    - {name: quad_heldout, eval: "quad_calm:levels/heldout", episodes: 300,
       label: "quad\nheldout"}
    - {name: quad_wind_main, eval: "quad_wind:levels/main", episodes: 300,
       label: "quad, wind\nmain"}
    - {name: quad_wind_heldout, eval: "quad_wind:levels/heldout", episodes: 300,
       label: "quad, wind\nheldout"}
  sources:
    - row: "sphere pilot (dagger_s2025)"
      runs: [docs/data/quadrotor/sphere_pilot/dagger_s2025_s2025]
      files: {quad_calm: [eval_quad_calm.json], quad_wind: [eval_quad_wind.json],
              sphere_wind: [eval_sphere_wind.json], sphere_calm: [eval_sphere_calm.json]}
    - {row: "quadrotor pilot", runs: ["docs/data/quadrotor/pilot/s[0-9]*"],
       files: {quad_calm: [eval_3x100.json], quad_wind: [eval_wind_3x100.json],
               sphere_calm: [eval_sphere_calm.json], sphere_wind: [eval_sphere_wind.json]}}
