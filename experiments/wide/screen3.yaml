# The wide pilot's third screen (issue 38), after screen2.yaml: flip (validation 0.60 / 0.47 /
# 0.58 / 0.65 at rounds 5-20, 1 x 200 0.63) was not worse than blend (0.49 / 0.57 / 0.59 /
# 0.47; 1 x 200 0.47) and photometric no better (0.555), so flip is the base here. A 100k
# run costs 10 CPU-minutes on this machine now (issue 26's 35-49 were measured beside 1-3
# other runs), so the fit and the data can grow within the 60 CPU-minute bar. One change
# each against screen2's flip_s2024 (seed 2024):
#   flip_fit4:  four times the fit, 1,200 gradient steps a round (dagger.max_updates_per_round)
#   flip_data3: three times the data at the same data per corridor: 300k env steps over 900
#               training corridors (60 rounds of 300 steps)
# Scored on a screening set of 200 wide-space corridors (generator seed 4700, no training
# stream's: those start at 2024) that every arm flies, screen2's too (the validation corridors
# differ with train_levels), and as screen2 on the training stream's 100 validation corridors
# and the run's own training corridors (1 x 200 each, calm, --max-steps auto); never
# levels/heldout*.
#   passnav sweep --config experiments/wide/screen3.yaml --out runs/wide_screen3 --workers 2
#   passnav report experiments/wide/screen3.yaml  # docs/data/wide_space/screen3/summary.*
preset: dagger_pilot
config: experiments/wide/blend.yaml
seeds: [2024]
workers: 2
level_sets:
  screen_wide:
    args: [--shape, mixed, --count, "200", --seed, "4700", --walls, "1-15", --spacing, "3", "6",
           --passage-size, "1.05", "2.4", --max-lateral-shift, none, --max-vertical-shift, none,
           --first-shade, random, --dark-band, "0.08", "0.36", --light-band, "0.58", "0.9",
           --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: flip_fit4, overrides: {dagger.augment: [flip], dagger.max_updates_per_round: 1200}}
  - {name: flip_data3, overrides: {dagger.augment: [flip], run.total_timesteps: 300000,
                                   dagger.train_levels: 900, dagger.val_every: 15}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_space/screen3
report:
  title: the wide pilot's third screen (seed 2024; training-stream corridors, never levels/heldout)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
