# The shipped sphere pilot (policies/dagger_s2025, trained on the sphere) flown zero-shot on
# the quadrotor (issue 34): how much do the dynamics and the body-fixed camera matter at the
# paper's 0.4 m/s? 3 x 100 deterministic episodes on main, gen1, gen2 and the held-out suite,
# calm and with wind gusts of 1.0 m/s^2; the sphere's own figures are the pilot's card
# (policies/dagger_s2025/eval_10x100.json) and docs/results.md. The same in one command:
#   passnav eval --drone quadrotor --policy policies/dagger_s2025/policy.pt --sets 3 \
#     --levels levels/main --levels levels/gen1 --levels levels/gen2 --levels levels/heldout
#   passnav sweep --config experiments/quadrotor/sphere_pilot.yaml --out runs/quad_sphere_pilot
rows:
  - {name: dagger_s2025, policy: policies/dagger_s2025/policy.pt}
seeds: [2025]
eval:
  levels: []
  conditions:
    - {name: quad_calm, drone: quadrotor, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
    - {name: quad_wind, drone: quadrotor, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: sphere_wind, drone: sphere, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
publish: docs/data/quadrotor/sphere_pilot
report:
  title: The sphere pilot dagger_s2025 flown zero-shot on the quadrotor (3 x 100 a set)
  tests:
    - {name: quad_main, eval: 'quad_calm:levels/main'}
    - {name: quad_gen1, eval: 'quad_calm:levels/gen1'}
    - {name: quad_gen2, eval: 'quad_calm:levels/gen2'}
    - {name: quad_heldout, eval: 'quad_calm:levels/heldout'}
    - {name: quad_wind_main, eval: 'quad_wind:levels/main'}
    - {name: quad_wind_heldout, eval: 'quad_wind:levels/heldout'}
    - {name: sphere_wind_main, eval: 'sphere_wind:levels/main'}
    - {name: sphere_wind_heldout, eval: 'sphere_wind:levels/heldout'}
