# Table 2 at the paper's 100k steps (docs/results.md, "Table 2 at 100k steps"): every
# finished run of the compare sweeps (each publishes its runs' small files to
# docs/data/table2_100k/per_run/ARM/), 3 x 100 deterministic episodes on main, gen1 and gen2
# (seeds 0-299, ± the std over the 3 sets; the claim), the update work (samples updated per
# env step), the training-rollout success and length pooled over 75-100k with its episode
# count (the last row alone holds 21-36 episodes, too few to rank rows) and the logged
# training minutes, beside the paper's Table 2 (its rollout success at 100k). Also
# writes passnav compare's table of all of them (compare.{json,csv,md}, compare_curves.png).
#   passnav compare --config experiments/table2/ARM.yaml --out runs/table2_ARM --workers 1
#   passnav report experiments/table2/report.yaml   # docs/data/table2_100k/summary.*
publish: docs/data/table2_100k
report:
  title: Table 2 at 100k steps
  training: true
  rollout_window: [75000, 100000]
  update_work: true
  compare: true
  tests:
    - {name: main, eval: "sets:levels/main"}
    - {name: gen1, eval: "sets:levels/gen1"}
    - {name: gen2, eval: "sets:levels/gen2"}
  sources:  # per_run/ARM: the arms in name order (passnav compare's table keeps this order)
    - {row: "offpolicy: {name}", runs: ["docs/data/table2_100k/per_run/offpolicy/*"],
       files: {sets: [result.json]}}
    - {row: "offpolicy_shared_cnn: {name}",
       runs: ["docs/data/table2_100k/per_run/offpolicy_shared_cnn/*"],
       files: {sets: [result.json]}}
    - {row: "paper: {name}", runs: ["docs/data/table2_100k/per_run/paper/*"],
       files: {sets: [result.json]}}
    - {row: "pilot_ppo: {name}", runs: ["docs/data/table2_100k/per_run/pilot_ppo/*"],
       files: {sets: [result.json]}}
  references:  # the paper's Table 2: training-rollout success at 100k
    - {row: "the paper: PPO-1", values: {window_rollout_success: 0.00}}
    - {row: "the paper: PPO-2", values: {window_rollout_success: 0.74}}
    - {row: "the paper: PPO-3", values: {window_rollout_success: 0.79}}
    - {row: "the paper: PPO-4", values: {window_rollout_success: 0.67}}
    - {row: "the paper: PPO-5", values: {window_rollout_success: 0.67}}
    - {row: "the paper: SAC", values: {window_rollout_success: 0.75}}
    - {row: "the paper: TD3", values: {window_rollout_success: 0.53}}
    - {row: "the paper: DDPG", values: {window_rollout_success: 0.40}}
