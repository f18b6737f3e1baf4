# The wide pilot's fourth screen (issue 38): the teacher's labels. passnav analyze student on
# screen2's flip student (docs/data/wide_space/diagnosis/student_errors_flip_s2024.json) found
# it under-steering everywhere, most where its label is not in view: on approach its lateral
# action is 0.54 of the teacher's on fresh corridors (0.63 on its own), near the wall 0.25,
# in the metre after a slab (where the blend look-ahead slides its target by the distance
# flown since the slab, which no frame shows) 0.31, and inside and just past a slab it steers
# against its label (gain -0.75 to -1.05). A regression to a label the image does not fix
# shrinks toward zero. One change against screen2's flip_s2024 (seed 2024, 100k env
# steps, the same training corridors), the teacher flown first on those 300 training
# corridors with wind 1.0 and tilt 0.1 (2 starts each: 600 of 600, passnav levels check --teacher):
#   flip_angle2:  far from a wall the teacher steers by the bearing alone (teacher.angle_gain
#                 2: closing time max(1.5 s, d / (2 x 0.4 m/s)))
# A second row (flip_blend03: the blend over 0.3 m, not 1 m) was stopped before it trained:
# flip_angle2's validation (0.83 / 0.91 / 0.91 at rounds 5 / 10 / 15) made it the base, and
# the blend went on top of it (screen5.yaml).
# Scored as screen3 (its screening set, generator seed 4700; validation and own corridors).
#   passnav sweep --config experiments/wide/screen4.yaml --out runs/wide_screen4 --workers 1
#   passnav report experiments/wide/screen4.yaml  # docs/data/wide_space/screen4/summary.*
preset: dagger_pilot
config: experiments/wide/blend.yaml
seeds: [2024]
workers: 1
level_sets:
  screen_wide:
    args: [--shape, mixed, --count, "200", --seed, "4700", --walls, "1-15", --spacing, "3", "6",
           --passage-size, "1.05", "2.4", --max-lateral-shift, none, --max-vertical-shift, none,
           --first-shade, random, --dark-band, "0.08", "0.36", --light-band, "0.58", "0.9",
           --corridor-shade, "0.4", "0.7", --no-map]
rows:
  - {name: flip_angle2, overrides: {dagger.augment: [flip], dagger.teacher.angle_gain: 2.0}}
eval:
  levels: []
  conditions:
    - {name: screen_1x200, levels: ["{sweep}/levels/screen_wide"], sets: 1, episodes: 200,
       max_steps: auto}
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_space/screen4
report:
  title: the wide pilot's fourth screen (seed 2024; training-stream corridors, never levels/heldout)
  training: true
  tests:
    - {name: screen, eval: "screen_1x200:{sweep}/levels/screen_wide", label: "screening set\n1 x 200"}
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
