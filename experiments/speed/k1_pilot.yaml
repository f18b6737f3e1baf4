# The K = 1 quadrotor pilot flown zero-shot at twice the speed (issue 39, item 5): the
# shipped policies/dagger_quad1224_s2024 (named dagger_quad_s2024 until 2026-12-25; issue 35's
# recipe on the 2026-12-24 body, trained at speed scale 1) at env.drone.speed_scale 2 on
# main and levels/heldout, calm and with wind gusts of 1.0 m/s^2, 3 x 100 a set. Its K = 1 evaluations are docs/data/quadrotor/pilot/s2024's; the K = 2
# pilots flown at K = 1 are experiments/speed/pilot_k2.yaml's k1_3x100.
#   passnav sweep --config experiments/speed/k1_pilot.yaml --out runs/k1_pilot --workers 1
#   passnav report experiments/speed/k1_pilot.yaml  # docs/data/speed_scale/k1_pilot/summary.*
rows:
  - {name: dagger_quad_s2024, policy: policies/dagger_quad1224_s2024/policy.pt}
seeds: [2024]
eval:
  levels: []
  conditions:
    - {name: k2_3x100, speed: 2.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: k2_wind_3x100, speed: 2.0, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
publish: docs/data/speed_scale/k1_pilot
report:
  title: the K = 1 quadrotor pilot dagger_quad_s2024 flown at speed x2 (3 x 100 a set)
  tests:
    - {name: k2_main, eval: 'k2_3x100:levels/main', label: "main\nat K = 2"}
    - {name: k2_heldout, eval: 'k2_3x100:levels/heldout', label: "heldout\nat K = 2"}
    - {name: k2_wind_main, eval: 'k2_wind_3x100:levels/main', label: "main, wind\nat K = 2"}
    - {name: k2_wind_heldout, eval: 'k2_wind_3x100:levels/heldout',
       label: "heldout, wind\nat K = 2"}
