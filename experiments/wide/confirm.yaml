# The wide pilot's confirmation (issue 38): experiments/wide/pilot.yaml (flip + the bearing
# law, 100k env steps), three seeds, each final pilot evaluated deterministically on every
# test of the issue's bars:
#   levels/heldout_wide 1 x 200 with each corridor's own step limit (--max-steps auto);
#   main, gen1, gen2 and levels/heldout 3 x 100 (the pilot's own space: no regression);
#   main with 15 % image noise 3 x 100;
#   the run's own validation corridors (the training stream's, 1 x 200: the shipped seed is
#   picked there, never on levels/heldout*) and its own training corridors (1 x 200: the
#   train/fresh gap).
# Seed 2024's run is screen4's flip_angle2_s2024 (the same config; copied, not retrained):
# the screens chose the recipe on its validation corridors and the screening set, never on
# the sets above. Resumable: finished runs and evaluations are skipped.
#   passnav sweep --config experiments/wide/confirm.yaml --out runs/wide_confirm --workers 2
#   passnav report experiments/wide/confirm.yaml  # docs/data/wide_space/confirm/summary.*
preset: dagger_pilot
config: experiments/wide/pilot.yaml
seeds: [2024, 2025, 2026]
run_name: "s{seed}"
workers: 2
eval:
  levels: []
  conditions:
    - {name: heldout_wide_1x200, levels: [levels/heldout_wide], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: regression_3x100, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout],
       sets: 3, episodes: 100}
    - {name: main_noise15_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.15}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_space/confirm
report:  # issue 38's bars (minimum over seeds)
  title: the wide pilot (flip + the bearing law, 100k env steps)
  training: true
  tests:
    - {name: heldout_wide, eval: "heldout_wide_1x200:levels/heldout_wide", bar: 0.97}
    - {name: main, eval: "regression_3x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "regression_3x100:levels/gen1", bar: 0.99}
    - {name: gen2, eval: "regression_3x100:levels/gen2", bar: 0.99}
    - {name: heldout, eval: "regression_3x100:levels/heldout", bar: 0.97}
    - {name: noise_0.15, eval: "main_noise15_3x100:levels/main", bar: 0.96,
       label: "main, noise 0.15"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
  weak_corridors: [heldout_wide]
  breakdown: heldout_wide
  eval_title: "validation: 100 training-stream corridors"
