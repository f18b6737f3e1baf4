# The cross table (issue 45): each shipped pilot on each body, levels/heldout, 3 x 100 a cell,
# calm and in gusts up to 5 m/s (and 8 m/s on the quadrotor; --max-steps auto): the quadrotor's default pilot
# policies/dagger_quad_s2024 and the sphere's policies/dagger_s2025 (each body's own pilot is
# its diagonal; the other cells are zero-shot).
#   passnav sweep --config experiments/quadrotor_faithful/cross.yaml --out runs/qf_cross --workers 1
#   passnav report experiments/quadrotor_faithful/cross.yaml
rows:
  - {name: quad_pilot, policy: policies/dagger_quad_s2024/policy.pt}
  - {name: sphere_pilot, policy: policies/dagger_s2025/policy.pt}
seeds: [2024]
eval:
  levels: []
  conditions:
    - {name: quad_calm, drone: quadrotor, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: quad_gust5, drone: quadrotor, gust: 5.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: quad_gust8, drone: quadrotor, gust: 8.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: sphere_calm, drone: sphere, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: sphere_gust5, drone: sphere, gust: 5.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
publish: docs/data/quadrotor_faithful/cross
report:
  title: each shipped pilot on each body, levels/heldout, 3 x 100 a cell
  tests:
    - {name: quad_calm, eval: 'quad_calm:levels/heldout', label: "quadrotor\ncalm"}
    - {name: quad_gust5, eval: 'quad_gust5:levels/heldout', label: "quadrotor\n5 m/s"}
    - {name: quad_gust8, eval: 'quad_gust8:levels/heldout', label: "quadrotor\n8 m/s"}
    - {name: sphere_calm, eval: 'sphere_calm:levels/heldout', label: "sphere\ncalm"}
    - {name: sphere_gust5, eval: 'sphere_gust5:levels/heldout', label: "sphere\n5 m/s"}
