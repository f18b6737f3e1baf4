# The paper's Table 3 and Table 4 (success) with the shipped paper pilot, beside the paper's
# figures (Table 3: 0.978 ± 0.037, 0.981 ± 0.026, 0.971 ± 0.041; Table 4: 0.954, 0.913,
# 0.762). Table 3: levels/main, gen1 (moved), gen2 (moved + spheres), 25 sets x 100
# deterministic episodes; Table 4: levels/main at 5 / 10 / 15 % image noise, 10 x 100. The
# files are policies/paper_s2024/eval_25x100.json and noise/robustness.json (the commands:
# experiments/paper/study.yaml); the cost table is `passnav bench --out docs/data/bench_cpu`.
#   passnav report experiments/paper/report.yaml   # docs/data/paper/summary.*
publish: docs/data/paper
report:
  title: The paper's configuration (Tables 3 and 4)
  metrics: [collision, timeout, length, reward]
  tests:
    - {name: main, eval: "sets:levels/main"}
    - {name: gen1, eval: "sets:levels/gen1"}
    - {name: gen2, eval: "sets:levels/gen2"}
    - {name: noise_0.05, eval: "noise:levels/main", noise: 0.05, label: "main, 5 % noise"}
    - {name: noise_0.1, eval: "noise:levels/main", noise: 0.1, label: "main, 10 % noise"}
    - {name: noise_0.15, eval: "noise:levels/main", noise: 0.15, label: "main, 15 % noise"}
  sources:
    - {row: paper preset, runs: [policies/paper_s2024],
       files: {sets: [eval_25x100.json], noise: [noise/robustness.json]}}
  references:
    - {row: "the paper (Tables 3, 4)",
       values: {main: 0.978, gen1: 0.981, gen2: 0.971, noise_0.05: 0.954, noise_0.1: 0.913,
                noise_0.15: 0.762}}
