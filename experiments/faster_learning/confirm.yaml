# Faster learning (issue 47), confirmation of the default recipe in bf16: dagger_quad with
# run.precision bf16 (the fit's forward and loss under bfloat16 autocast) and dagger.val_every 4
# (the final weights are the same as with validation every round), the full 80k budget, 3 seeds,
# each evaluated on the shipped recipe's bars (experiments/quadrotor_faithful/confirm.yaml,
# 3 x 100 a set): main, gen1, gen2; levels/heldout calm and in gusts up to 5 and 8 m/s; main at
# 15 % image noise. Seed 2024 is screen 1's run (experiments/faster_learning/screen.yaml, row bf16).
#   passnav sweep --config experiments/faster_learning/confirm.yaml --out runs/fl_confirm --workers 2
#   passnav report experiments/faster_learning/confirm.yaml
preset: dagger_quad
base:
  run.precision: bf16
  dagger.val_every: 4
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
publish: docs/data/faster_learning/confirm
report:
  title: the default recipe in bf16 (dagger_quad, run.precision bf16), 3 x 100 a set
  tests:  # the shipped recipe's bars (minimum over seeds)
    - {name: main, eval: "3x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "3x100:levels/gen1", bar: 0.99}
    - {name: gen2, eval: "3x100:levels/gen2", bar: 0.99}
    - {name: heldout, eval: "3x100:levels/heldout", bar: 0.97}
    - {name: heldout_gust5, eval: "gust5:levels/heldout", bar: 0.97}
    - {name: heldout_gust8, eval: "gust8:levels/heldout", bar: 0.95}
    - {name: main_noise15, eval: "noise_0.15:levels/main", bar: 0.96}
