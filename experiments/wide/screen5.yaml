# The wide pilot's fifth screen (issue 38), after screen4: the bearing law (teacher.angle_gain
# 2) lifted validation from flip's 0.60 / 0.47 to 0.83 / 0.91 at rounds 5 / 10, the labels'
# visibility the lever that fit, data and photometric augmentation were not. What is left of
# the labels the camera cannot fix: within c x u x closing_time = 1.2 m of a wall the law is
# still the metric one, and after a slab the blend slides over the metre flown since it. One
# change each against screen4's flip_angle2_s2024 (seed 2024, 100k env steps, the same
# training corridors), each teacher flown first on those 300 training corridors with wind 1.0
# and tilt 0.1 (2 starts each: 600 of 600, passnav levels check --teacher):
#   flip_angle2_ct1:     closing time 1.0 s, not 1.5 (the bearing law holds to 0.8 m)
#   flip_angle2_blend03: the blend slides over 0.3 m, not 1 m
# Scored as screen3 (its screening set, generator seed 4700; validation and own corridors).
#   passnav sweep --config experiments/wide/screen5.yaml --out runs/wide_screen5 --workers 2
#   passnav report experiments/wide/screen5.yaml  # docs/data/wide_space/screen5/summary.*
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
  - {name: flip_angle2_ct1, overrides: {dagger.augment: [flip], dagger.teacher.angle_gain: 2.0,
                                        dagger.teacher.closing_time: 1.0}}
  - {name: flip_angle2_blend03, overrides: {dagger.augment: [flip], dagger.teacher.angle_gain: 2.0,
                                            dagger.teacher.blend_distance: 0.3}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_space/screen5
report:
  title: the wide pilot's fifth screen (seed 2024; training-stream corridors, never levels/heldout)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
