# The quadrotor pilot on the faithful body (issue 45), screen 1: one change against the
# recipe, seed 2024, the full 80k budget. Rows:
#   recipe: dagger_quad as it is (`passnav train --curriculum --drone quadrotor`): wind as the
#           legacy push, U(0, 1.0) m/s^2 an episode (about 12 m/s of air on this body);
#   gusts8: the same with the wind as air speed instead, U(0, 8) m/s an episode
#           (dagger.gust_max 8, wind_max 0), the bar's top speed.
# Every teacher check flies its training corridors with the row's largest wind first and drops
# those it fails. Decided on a screening set (200 corridors of the whole space, generator
# seed 4800, never levels/heldout) calm and in gusts of 5 and 8 m/s, and on the runs' own
# validation corridors.
#   passnav sweep --config experiments/quadrotor_faithful/screen.yaml --out runs/qf_screen --workers 2
#   passnav report experiments/quadrotor_faithful/screen.yaml
preset: dagger_quad
rows:
  - {name: recipe}
  - {name: gusts8, overrides: {dagger.wind_max: 0.0, dagger.gust_max: 8.0}}
seeds: [2024]
level_sets:  # levels/heldout's options (the whole space) at another evaluation seed
  screening:
    args: [--shape, mixed, --count, "200", --seed, "4800", --walls, "3-8", --spacing, "3", "5",
           --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
           --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
eval:
  levels: []
  conditions:
    - {name: calm, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
    - {name: gust5, gust: 5.0, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
    - {name: gust8, gust: 8.0, sets: 2, episodes: 100, levels: ['{sweep}/levels/screening']}
publish: docs/data/quadrotor_faithful/screen
report:
  title: the quadrotor pilot on the faithful body, screen 1 (seed 2024)
  tests:
    - {name: calm, eval: 'calm:{sweep}/levels/screening'}
    - {name: gust5, eval: 'gust5:{sweep}/levels/screening'}
    - {name: gust8, eval: 'gust8:{sweep}/levels/screening'}
