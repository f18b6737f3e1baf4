# SAC at ratio 1 with SB3's heads (experiments/table2/offpolicy_sac_ratio1.yaml, issue 36),
# 100k steps, read out at its snapshots and at the end: 3 x 100 deterministic episodes on
# main, gen1 and gen2 (seeds 0-299) of the checkpoints after rows 15 and 24 (30,720 and
# 49,152 env steps; row 15: `passnav eval --policy RUN/checkpoints/update_0015.zip --sets 3
# --episodes 100 --out RUN/eval_at30k`; row 24: the sweep's at50k condition) and of the
# final policy, its training rollouts pooled over 25k windows and its update work. At row 24
# it has made about as many gradient steps (48k) as the ratio-1/2 run in its 100k.
#   passnav report experiments/table2/offpolicy_sac_ratio1_report.yaml   # .../ratio1/ratio1.*
publish: docs/data/table2_100k/ratio1
report:
  title: SAC at ratio 1, SB3 heads, at its snapshots and at 100k
  training: true
  rollout_window: [75000, 100000]
  update_work: true
  file: ratio1
  tests:
    - {name: main_30k, eval: "at30k:levels/main"}
    - {name: gen1_30k, eval: "at30k:levels/gen1"}
    - {name: gen2_30k, eval: "at30k:levels/gen2"}
    - {name: main_49k, eval: "at50k:levels/main"}
    - {name: gen1_49k, eval: "at50k:levels/gen1"}
    - {name: gen2_49k, eval: "at50k:levels/gen2"}
    - {name: main_100k, eval: "sets:levels/main"}
    - {name: gen1_100k, eval: "sets:levels/gen1"}
    - {name: gen2_100k, eval: "sets:levels/gen2"}
  sources:
    - {row: "{name}", runs: ["docs/data/table2_100k/per_run/offpolicy/SAC_ratio1_sb3heads_s2024"],
       files: {at30k: [eval_at30k.json], at50k: [eval_at50k.json], sets: [result.json]}}
