# The ablation's table (docs/history.md, "Closing the gap on the paper's protocol"): the best
# configuration on the paper's protocol with one change undone at a time, and PLR at 200k
# steps, beside the paper's Table 3. Its rows are other studies' runs (ablation/study.yaml,
# plr_long/study.yaml, plr_reward1/study.yaml and shipped policies), each a deterministic
# evaluation of its final policy (sets x 100 episodes, seed 0; held-out: 1 x 100 on the
# curriculum experiment's 100 corridors, seed 9000).
#   passnav report experiments/ablation/report.yaml   # docs/data/ablation/summary.*
publish: docs/data/ablation
report:
  title: Ablation on the paper's protocol
  training: true  # final rollout success and training minutes beside
  metrics: [collision, length]
  tests:
    - {name: main, eval: "sets:levels/main"}
    - {name: gen1, eval: "sets:levels/gen1"}
    - {name: gen2, eval: "sets:levels/gen2"}
    - {name: heldout, eval: "heldout:runs/heldout_s9000"}
  sources:
    - {row: "paper (Table 1 exactly)", runs: [policies/paper_s2024],
       files: {sets: [eval_25x100.json]}}
    - {row: "no fast: paper + reward x0.1 + std e^-1", runs: [policies/tuned_s2024],
       files: {sets: [eval_10x100.json]}}
    - {row: "no reward scale: fast + std e^-1", runs: ["docs/data/ablation/no_reward_scale_s*"],
       files: {sets: [eval_10x100.json]}}
    - {row: "no action std: fast + reward x0.1", runs: [docs/data/ablation/no_action_std_s2024],
       files: {sets: [eval_3x100.json]}}
    - {row: "value_coef: fast + reward x0.1 + std e^-1, vf_coef 100",
       runs: [docs/data/ablation/value_coef_s2024], files: {sets: [eval_3x100.json]}}
    - {row: "fast_tuned: fast + reward x0.1 + std e^-1", runs: [policies/fast_tuned_s2024],
       files: {sets: [eval_sets.json], heldout: [eval_sets.json]}}
    - {row: "fast_tuned + PLR, 200k", runs: [docs/data/ablation/plr200_s2024],
       files: {sets: [eval_10x100.json], heldout: [eval_heldout.json]}}
    - {row: "fast + std e^-1 + PLR, 200k (reward x1)",
       runs: [policies/plr_reward1_s2024, docs/data/ablation/plr_reward1_s2025],
       files: {sets: [eval_10x100.json], heldout: [eval_heldout.json]}}
  references:
    - {row: "paper (Table 3)", values: {main: 0.978, gen1: 0.981, gen2: 0.971}}
