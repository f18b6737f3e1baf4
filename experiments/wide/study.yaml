# The wide pilot's confirmation (issue 26): 3 seeds of the screen's best arm, each evaluated on
# every test of the issue's goal table. Not run: no arm of the screen came near the bar
# (validation 0.32-0.50 at the last round against 0.97; docs/history.md, "The wide space"), so
# its minimum over seeds could not meet it. Resumable: finished runs are skipped.
#   passnav sweep --config experiments/wide/study.yaml --out runs/wide_study --workers 1
# Each run: RUN/eval_NAME.{json,csv} (difficulty bins included), RUN/train_time.json (the
# training process's CPU seconds), RUN/result.json.
preset: dagger_pilot
config: experiments/wide/blend.yaml   # the best validation at any round (0.59)
seeds: [2024, 2025, 2026]
workers: 1
eval:
  levels: []            # every evaluation is a named condition below
  conditions:
    - {name: heldout_wide_10x100, levels: [levels/heldout_wide], sets: 10, episodes: 100}
    - {name: regression_10x100, levels: [levels/heldout, levels/main, levels/gen1, levels/gen2],
       sets: 10, episodes: 100}
    - {name: heldout_wide_wind_tilt_3x100, levels: [levels/heldout_wide], sets: 3, episodes: 100,
       wind: 1.0, tilt: 0.1}
    - {name: main_noise15_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.15}
    - {name: train_gap_1x300, levels: ["{run}/levels/train"], sets: 1, episodes: 300}
publish: docs/data/wide_space/confirm
report:  # issue 26's goal table (minimum over seeds); passnav report experiments/wide/study.yaml
  title: the wide pilot
  tests:
    - {name: heldout_wide, eval: "heldout_wide_10x100:levels/heldout_wide", bar: 0.97}
    - {name: heldout, eval: "regression_10x100:levels/heldout", bar: 0.99}
    - {name: main, eval: "regression_10x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "regression_10x100:levels/gen1", bar: 0.99}
    - {name: gen2, eval: "regression_10x100:levels/gen2", bar: 0.99}
    - {name: wide_wind_tilt, eval: "heldout_wide_wind_tilt_3x100:levels/heldout_wide",
       bar: 0.95, label: "heldout_wide\nwind+tilt"}
    - {name: noise_0.15, eval: "main_noise15_3x100:levels/main", bar: 0.97,
       label: "main, noise 0.15"}
  weak_corridors: [heldout_wide]
  breakdown: heldout_wide
  eval_title: "validation: 100 training-stream corridors"
