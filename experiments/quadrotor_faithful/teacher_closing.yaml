# The teacher's ceiling in gusts (issue 45, diagnosis): where the default pilot fails in gusts
# up to 8 m/s on levels/heldout, half of its failures are its teacher's too (the drone blown
# up or sideways faster than the teacher's law corrects; runs of passnav analyze failures in
# docs/data/quadrotor_faithful/diagnosis/). Does a teacher that closes faster fly more of them?
# The dagger_quad teacher (closing time 1.5 s, the blended look-ahead at 1 m) against closing
# times of 1.0 and 0.75 s, flown blind on the screening set of screen.yaml (200 corridors of
# the whole space, generator seed 4800; never levels/heldout), calm and in gusts of 5 and 8 m/s.
#   passnav sweep --config experiments/quadrotor_faithful/teacher_closing.yaml --out runs/qf_teacher_closing
#   passnav report experiments/quadrotor_faithful/teacher_closing.yaml
rows:
  - {name: ct1.5, teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}}
  - {name: ct1.0, teacher: {closing_time: 1.0, lookahead: blend, blend_distance: 1.0}}
  - {name: ct0.75, teacher: {closing_time: 0.75, lookahead: blend, blend_distance: 1.0}}
seeds: [0]  # unused: the teacher has no seed; episode k is seeded k
level_sets:  # levels/heldout's options (the whole space) at another evaluation seed
  screening:
    args: [--shape, mixed, --count, "200", --seed, "4800", --walls, "3-8", --spacing, "3", "5",
           --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
           --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
eval:
  levels: []
  conditions:
    - {name: calm, drone: quadrotor, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
    - {name: gust5, drone: quadrotor, gust: 5.0, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
    - {name: gust8, drone: quadrotor, gust: 8.0, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
publish: docs/data/quadrotor_faithful/teacher_closing
report:
  title: The teacher's closing time on the quadrotor, screening set, 2 x 100 a cell
  tests:
    - {name: calm, eval: 'calm:{sweep}/levels/screening', label: calm}
    - {name: gust5, eval: 'gust5:{sweep}/levels/screening', label: '5 m/s'}
    - {name: gust8, eval: 'gust8:{sweep}/levels/screening', label: '8 m/s'}
