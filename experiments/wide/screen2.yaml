# The wide pilot's second screen (issue 38), after issue 26's (blend.yaml and its three arms):
# the student fitted its own 300 corridors (0.775) but flew fresh ones of the same stream at
# 0.47, and failed 3-5x more often on fresh corridors at the same bearing: short of
# invariance. One change each against blend.yaml (seed 2024, 100k env steps, the same
# training corridors), and blend itself, the control, under today's code (issue 26's run,
# docs/data/wide_space/screen_blend_s2024, kept no checkpoint to fly the screening set with):
#   blend:       blend.yaml as it is
#   flip:        every fit minibatch mirrors half its samples left-right, lateral label negated
#                (dagger.augment [flip]; a symmetry of the corridor, tests/test_dagger_augment.py)
#   photometric: brightness, contrast, gamma and a cutout in every fit minibatch
#                (dagger.augment [photometric])
# Scored on the training stream's 100 validation corridors and the run's own training
# corridors (1 x 200 each, calm, --max-steps auto), never levels/heldout*.
#   passnav sweep --config experiments/wide/screen2.yaml --out runs/wide_screen2 --workers 2
#   passnav report experiments/wide/screen2.yaml  # docs/data/wide_space/screen2/summary.*
preset: dagger_pilot
config: experiments/wide/blend.yaml
seeds: [2024]
workers: 2
rows:
  - {name: blend, overrides: {}}   # the control: blend.yaml as it is, under today's code
  - {name: flip, overrides: {dagger.augment: [flip]}}
  - {name: photometric, overrides: {dagger.augment: [photometric]}}
eval:
  levels: []
  conditions:
    - {name: val_1x200, levels: ["{run}/levels/val"], sets: 1, episodes: 200, max_steps: auto}
    - {name: own_1x200, levels: ["{run}/levels/train"], sets: 1, episodes: 200, max_steps: auto}
publish: docs/data/wide_space/screen2
report:
  title: the wide pilot's second screen (seed 2024; training-stream corridors, never levels/heldout)
  training: true
  tests:
    - {name: validation, eval: "val_1x200:{run}/levels/val", label: "validation\n1 x 200"}
    - {name: own, eval: "own_1x200:{run}/levels/train", label: "own corridors\n1 x 200"}
