# The curriculum experiment (issue 6; docs/history.md, "Curriculum"): fixed levels/main vs
# the ladder vs PLR vs random corridors, 100k env steps, seeds 2024 and 2025; only the level
# source differs between arms (experiments/curriculum/base.yaml: the fast preset, reward x0.1,
# initial action std e^-1). Each final policy is evaluated deterministically, 1 x 100 on
# levels/main, gen1, gen2 and 100 fresh held-out corridors (both shapes, the full offset range,
# seed 9000, which no run trains on), and on levels/main at 15 % image noise.
#   passnav sweep --config experiments/curriculum/study.yaml --out runs/curriculum --workers 1
#   passnav report experiments/curriculum/study.yaml   # docs/data/curriculum/summary.*
# Resumable: finished runs and evaluations are skipped, interrupted runs resume.
preset: fast
config: experiments/curriculum/base.yaml
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
rows:
  - {name: fixed}
  - {name: ladder, overrides: {curriculum.kind: ladder}}
  - {name: plr, overrides: {curriculum.kind: plr}}
  - {name: random, overrides: {curriculum.kind: random}}
seeds: [2024, 2025]
workers: 1
level_sets:
  heldout_s9000: {args: [--shape, mixed, --count, "100", --seed, "9000"]}
eval:
  levels: []
  conditions:
    - {name: sets, levels: [levels/main, levels/gen1, levels/gen2, "{sweep}/levels/heldout_s9000"],
       episodes: 100}
    - {name: noise15, levels: [levels/main], episodes: 100, noise: 0.15}
# Each finished run's small files go to docs/data/curriculum/ARM_sSEED/ (the committed
# docs/data/curriculum.{csv,json} came before: their runs' files were never committed), and
# `passnav report experiments/curriculum/study.yaml` tabulates them there.
publish: docs/data/curriculum
report:
  title: Curriculum (fixed vs ladder vs PLR vs random), 100k steps
  training: true
  metrics: [collision]
  tests:
    - {name: main, eval: "sets:levels/main"}
    - {name: gen1, eval: "sets:levels/gen1"}
    - {name: gen2, eval: "sets:levels/gen2"}
    - {name: heldout, eval: "sets:{sweep}/levels/heldout_s9000", label: "held-out 100"}
    - {name: noise15, eval: "noise15:levels/main", label: "main, 15 % noise"}
