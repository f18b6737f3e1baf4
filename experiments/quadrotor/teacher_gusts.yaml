# The teacher on the faithful quadrotor (issue 44: simple_flight as it is, wind as air speed):
# the dagger_quad preset's privileged scripted teacher (closing time 1.5 s, the blending
# look-ahead at 1 m; the dagger_pilot teacher), flown blind on levels/heldout, 3 x 100 a cell:
# calm at speed scale K = 1, 2 and 4, and at K = 1 in gusts of 3, 5, 8, 10 and 12 m/s of air
# speed (disturbances.gust_speed; 0 m/s is the calm K = 1 cell). Its gains were not tuned:
# the teacher is the one every quadrotor pilot so far learned from.
#   passnav sweep --config experiments/quadrotor/teacher_gusts.yaml --out runs/quad_teacher_gusts
#   passnav report experiments/quadrotor/teacher_gusts.yaml   # the table and the figure
rows:
  - {name: teacher, teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}}
seeds: [0]  # unused: the teacher has no seed; episode k is seeded k
eval:
  levels: []
  conditions:
    - {name: calm_k1, drone: quadrotor, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: calm_k2, drone: quadrotor, speed: 2.0, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: calm_k4, drone: quadrotor, speed: 4.0, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: gust3, drone: quadrotor, gust: 3.0, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: gust5, drone: quadrotor, gust: 5.0, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: gust8, drone: quadrotor, gust: 8.0, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: gust10, drone: quadrotor, gust: 10.0, sets: 3, episodes: 100, levels: [levels/heldout]}
    - {name: gust12, drone: quadrotor, gust: 12.0, sets: 3, episodes: 100, levels: [levels/heldout]}
publish: docs/data/quadrotor/teacher_gusts
report:
  title: The teacher on the faithful quadrotor, levels/heldout, 3 x 100 a cell
  tests:  # in order of gust speed (the figure's x), then the faster calm flights
    - {name: calm_k1, eval: 'calm_k1:levels/heldout', label: '0 m/s'}
    - {name: gust3, eval: 'gust3:levels/heldout', label: '3 m/s'}
    - {name: gust5, eval: 'gust5:levels/heldout', label: '5 m/s'}
    - {name: gust8, eval: 'gust8:levels/heldout', label: '8 m/s'}
    - {name: gust10, eval: 'gust10:levels/heldout', label: '10 m/s'}
    - {name: gust12, eval: 'gust12:levels/heldout', label: '12 m/s'}
    - {name: calm_k2, eval: 'calm_k2:levels/heldout', label: 'calm, K=2'}
    - {name: calm_k4, eval: 'calm_k4:levels/heldout', label: 'calm, K=4'}
