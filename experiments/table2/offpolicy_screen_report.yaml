# The off-policy screens at 30k steps (issues 24 and 36), one table: every run folder of
# docs/data/offpolicy_screen/, its training rollouts pooled over 20-30k (success, length,
# episodes: what the screens decide on) and its update work (samples updated per env step);
# the runs of issue 36's screens also hold the sweep's 3 x 100 deterministic evaluations on
# main, gen1 and gen2 (issue 24's were decided on the rollouts alone and hold none).
#   passnav report experiments/table2/offpolicy_screen_report.yaml   # .../screens.*
publish: docs/data/offpolicy_screen
report:
  title: Off-policy screens at 30k steps
  training: true
  rollout_window: [20000, 30000]
  update_work: true
  file: screens
  tests:
    - {name: main, eval: "sets:levels/main"}
    - {name: gen1, eval: "sets:levels/gen1"}
    - {name: gen2, eval: "sets:levels/gen2"}
  sources:
    - {row: "{name}", runs: ["docs/data/offpolicy_screen/*"], files: {sets: [result.json]},
       seed: 2024}
