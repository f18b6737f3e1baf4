# The pilot's teacher (docs/results.md, "A teacher for the camera pilot"): the privileged
# scripted teacher of the dagger_pilot preset (closing time 1.5 s, the blending look-ahead at
# 1 m) on the pilots' episodes: 3 x 100 deterministic on main, gen1, gen2 and the held-out
# suite, and on the held-out suite with wind 1.0 m/s^2 and camera tilt 0.1. An evaluation
# study (rows: teacher:, no training); its flights are blind (no camera: the same flight,
# ~15x cheaper). The same in one command: passnav eval --teacher --sets 3 --levels ...
#   passnav sweep --config experiments/dagger/teacher.yaml --out runs/teacher
# The committed files (docs/data/teachers/eval_3x100_teacher.json, wind_tilt_3x100_teacher.json;
# experiments/dagger/eval_teacher.py, which this replaced) flew the 240 Hz flight of their day;
# today's 40 Hz flight gives the same success on main, gen2 and the held-out suite (1.000,
# checked 2026-12-17) with other rewards.
rows:
  - {name: teacher, teacher: {closing_time: 1.5, lookahead: blend, blend_distance: 1.0}}
seeds: [0]  # unused: the teacher has no seed; episode k is seeded k
eval:
  levels: []
  conditions:
    - {name: 3x100, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout], sets: 3,
       episodes: 100}
    - {name: wind_tilt_3x100, levels: [levels/heldout], sets: 3, episodes: 100, wind: 1.0,
       tilt: 0.1}
