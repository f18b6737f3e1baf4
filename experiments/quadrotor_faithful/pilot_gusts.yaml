# The default pilot's gust curve beside its teacher's (issue 45): policies/dagger_quad_s2024
# and the dagger_quad teacher (closing time 1.5 s, the blended look-ahead at 1 m; flown blind)
# on levels/heldout calm and in gusts of 3, 5, 8, 10 and 12 m/s, 3 x 100 a cell, --max-steps
# auto (the pilot's 5 and 8 m/s cells repeat its confirmation's, confirm.yaml seed 2024).
#   passnav sweep --config experiments/quadrotor_faithful/pilot_gusts.yaml --out runs/qf_pilot_gusts --workers 1
#   passnav report experiments/quadrotor_faithful/pilot_gusts.yaml   # the curve, 0-12 m/s
rows:
  - {name: pilot, policy: policies/dagger_quad_s2024/policy.pt}
  - {name: teacher, teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}}
seeds: [2024]
eval:
  levels: []
  conditions:
    - {name: gust0, drone: quadrotor, gust: 0.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust3, drone: quadrotor, gust: 3.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust5, drone: quadrotor, gust: 5.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust8, drone: quadrotor, gust: 8.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust10, drone: quadrotor, gust: 10.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust12, drone: quadrotor, gust: 12.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
publish: docs/data/quadrotor_faithful/pilot_gusts
report:
  title: pilot and teacher in gusts, levels/heldout, 3 x 100
  tests:
    - {name: gust0, eval: 'gust0:levels/heldout', label: '0 m/s'}
    - {name: gust3, eval: 'gust3:levels/heldout', label: '3 m/s'}
    - {name: gust5, eval: 'gust5:levels/heldout', label: '5 m/s'}
    - {name: gust8, eval: 'gust8:levels/heldout', label: '8 m/s'}
    - {name: gust10, eval: 'gust10:levels/heldout', label: '10 m/s'}
    - {name: gust12, eval: 'gust12:levels/heldout', label: '12 m/s'}
