# The paper's tables with the shipped policy (docs/results.md, "The paper's configuration"
# and "Image noise"): an evaluation study, no training (rows: policy:). Table 3: main, gen1
# (moved), gen2 (moved + spheres), 25 sets x 100 deterministic episodes; Table 4's success:
# levels/main at 5 / 10 / 15 % image noise, 10 x 100. Each run folder gets eval_NAME.json.
#   passnav sweep --config experiments/paper/study.yaml --out runs/paper --workers 2
# Table 4's figures (success and action spread against noise) and the cost table are one
# command each (the committed files are policies/paper_s2024/eval_25x100.json and noise/):
#   passnav robustness --policy policies/paper_s2024/policy.pt --noise 0.05 --noise 0.1 \
#     --noise 0.15 --levels levels/main --sets 10 --episodes 100 --out policies/paper_s2024/noise
#   passnav bench --out docs/data/bench_cpu
#   passnav report experiments/paper/report.yaml   # the table, beside the paper's figures
rows:
  - {name: paper, policy: "policies/paper_s{seed}/policy.pt"}
seeds: [2024]
eval:
  levels: []
  conditions:
    - {name: 25x100, levels: [levels/main, levels/gen1, levels/gen2], sets: 25, episodes: 100}
    - {name: noise_0.05_10x100, levels: [levels/main], sets: 10, episodes: 100, noise: 0.05}
    - {name: noise_0.1_10x100, levels: [levels/main], sets: 10, episodes: 100, noise: 0.1}
    - {name: noise_0.15_10x100, levels: [levels/main], sets: 10, episodes: 100, noise: 0.15}
