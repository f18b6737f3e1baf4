# The K = 2 quadrotor pilot on the faithful body (issue 45, item 5): the faithful-body recipe
# (experiments/quadrotor_faithful/confirm.yaml: dagger_quad, the wind as air speed, gusts up
# to 8 m/s drawn per episode) with env.drone.speed_scale 2 (0.8 m/s forward, up to 1.2 m/s
# across, each action held 0.25 s). One seed (the issue asks for the K = 2 option retrained,
# not a 3-seed confirmation). Evaluated deterministically, 3 x 100 a set: main and
# levels/heldout calm; levels/heldout with gusts up to 5 m/s; and zero-shot at K = 1.
#   passnav sweep --config experiments/quadrotor_faithful/pilot_k2.yaml --out runs/qf_k2 --workers 1
#   passnav report experiments/quadrotor_faithful/pilot_k2.yaml
preset: dagger_quad
base:
  env.drone.speed_scale: 2.0
  dagger.wind_max: 0.0
  dagger.gust_max: 8.0
seeds: [2024]
run_name: "s{seed}"
workers: 1
eval:
  levels: []
  conditions:
    - {name: 3x100, sets: 3, episodes: 100, levels: [levels/main, levels/heldout]}
    - {name: gust5, gust: 5.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust8, gust: 8.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
publish: docs/data/quadrotor_faithful/pilot_k2
report:
  title: the K = 2 quadrotor pilot on the faithful body (gust_max 8 m/s), 3 x 100 a set
  tests:  # the issue's bars
    - {name: main, eval: "3x100:levels/main", bar: 0.99}
    - {name: heldout, eval: "3x100:levels/heldout", bar: 0.95}
    - {name: heldout_gust5, eval: "gust5:levels/heldout", bar: 0.95}
    - {name: heldout_gust8, eval: "gust8:levels/heldout"}
