# The wide pilot's sixth screen (issue 38), after the recipe's confirmation was started:
# three times the data on top of the recipe (experiments/wide/pilot.yaml). On flip alone
# (screen3) 300k env steps over 900 corridors lifted the screening set from 0.595 to 0.695 and
# its own corridors from 0.79 to 0.85 (validation 0.63 -> 0.62, on other corridors); with the
# bearing law the student's fresh corridors fail most at bearings of 25-35 degrees (0.079 a
# transition, 0.010 on its own: docs/data/wide_space/bearing/), the rarest states of its data.
# One change against screen4's flip_angle2_s2024 (seed 2024):
#   pilot_data3: 300k env steps over 900 training corridors (60 rounds of 300 steps),
#                validated every 15 rounds
# Scored as screen3 (its screening set, generator seed 4700; validation and own corridors).
#   passnav sweep --config experiments/wide/screen6.yaml --out runs/wide_screen6 --workers 1
#   passnav report experiments/wide/screen6.yaml  # docs/data/wide_space/screen6/summary.*
preset: dagger_pilot
config: experiments/wide/pilot.yaml
seeds: [2024]
workers: 1
level_sets:
  screen_wide:
    args: [--shape, mixed, --count, "200", --seed, "4700", --walls, "1-15", --spacing, "3", "6",
           --passage-size, "1.05", "2.4", --max-lateral-shift, none, --max-vertical-shift, none,
           --first-shade, random, --dark-band, "0.08", "0.36", --light-band, "0.58", "0.9",
           --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: pilot_data3, overrides: {run.total_timesteps: 300000, dagger.train_levels: 900,
                                    dagger.val_every: 15}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_space/screen6
report:
  title: the wide pilot's sixth screen (seed 2024; training-stream corridors, never levels/heldout)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
