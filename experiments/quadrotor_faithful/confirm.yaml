# The quadrotor pilot on the faithful body (issue 45), confirmation: screen 1's winner
# (dagger_quad with the wind as air speed, dagger.gust_max 8 m/s: its screening set calm,
# 5 and 8 m/s, experiments/quadrotor_faithful/screen.yaml) at 3 seeds, the full 80k budget,
# each evaluated on the issue's bars (3 x 100 a set): main, gen1, gen2; levels/heldout calm and
# in gusts up to 5 and 8 m/s; main at 15 % image noise. Seed 2024 is the screen's run.
#   passnav sweep --config experiments/quadrotor_faithful/confirm.yaml --out runs/qf_confirm --workers 2
#   passnav report experiments/quadrotor_faithful/confirm.yaml
preset: dagger_quad
base:
  dagger.wind_max: 0.0
  dagger.gust_max: 8.0
seeds: [2024, 2025, 2026]
run_name: "s{seed}"
eval:
  levels: []
  conditions:
    - {name: 3x100, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
    - {name: gust5, gust: 5.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: gust8, gust: 8.0, sets: 3, episodes: 100, max_steps: auto, levels: [levels/heldout]}
    - {name: noise_0.15, noise: 0.15, sets: 3, episodes: 100, levels: [levels/main]}
publish: docs/data/quadrotor_faithful/confirm
report:
  title: the quadrotor pilot on the faithful body (gust_max 8 m/s), 3 x 100 a set
  tests:  # the issue's bars (minimum over seeds)
    - {name: main, eval: "3x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "3x100:levels/gen1", bar: 0.99}
    - {name: gen2, eval: "3x100:levels/gen2", bar: 0.99}
    - {name: heldout, eval: "3x100:levels/heldout", bar: 0.97}
    - {name: heldout_gust5, eval: "gust5:levels/heldout", bar: 0.97}
    - {name: heldout_gust8, eval: "gust8:levels/heldout", bar: 0.95}
    - {name: main_noise15, eval: "noise_0.15:levels/main", bar: 0.96}
