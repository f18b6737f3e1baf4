# SAC at ratio 1 with SB3's heads (experiments/table2/offpolicy_sac_ratio1.yaml, issue 36),
# read out at its snapshots: 3 x 100 deterministic episodes on main, gen1 and gen2 (seeds
# 0-299) of the checkpoints after rows 15 and 24 (30,720 and 49,152 env steps; `passnav eval
# --policy RUN/checkpoints/update_00NN.zip --sets 3 --episodes 100 --out RUN/eval_atNNk`),
# its training rollouts pooled over 25-49k and its update work. The run did not reach 100k
# in the session (docs/results.md says where it stopped); its folder is
# docs/data/table2_100k/partial/, outside per_run/ (whose runs are full-budget ones).
#   passnav report experiments/table2/offpolicy_sac_ratio1_report.yaml   # .../ratio1.*
publish: docs/data/table2_100k/partial
report:
  title: SAC at ratio 1, SB3 heads, at its snapshots
  training: true
  rollout_window: [24576, 49152]
  update_work: true
  file: ratio1
  tests:
    - {name: main_30k, eval: "at30k:levels/main"}
    - {name: gen1_30k, eval: "at30k:levels/gen1"}
    - {name: gen2_30k, eval: "at30k:levels/gen2"}
    - {name: main_49k, eval: "at49k:levels/main"}
    - {name: gen1_49k, eval: "at49k:levels/gen1"}
    - {name: gen2_49k, eval: "at49k:levels/gen2"}
  sources:
    - {row: "{name}", runs: ["docs/data/table2_100k/partial/SAC_ratio1_sb3heads_s2024"],
       files: {at30k: [eval_at30k.json], at49k: [eval_at49k.json]}}
