# Issue 4: does a longer PLR budget close the gap to the paper's held-out numbers? The PLR arm
# of the curriculum experiment (experiments/curriculum/study.yaml, seed 2024, 100k steps)
# continued to 200k steps with its own settings (a copy of its run, resumed), then evaluated
# deterministically: levels/main, gen1, gen2 over 10 sets x 100 episodes, and, as in the
# curriculum experiment, 1 x 100 on its 100 held-out corridors (seed 9000, generated here
# byte for byte as there) and on main at 15 % image noise. Result: docs/history.md, "Closing
# the gap on the paper's protocol"; data: docs/data/ablation/plr200_s2024/.
#   passnav sweep --config experiments/curriculum/study.yaml --out runs/curriculum --workers 1
#   passnav sweep --config experiments/plr_long/study.yaml --out runs/plr_long --workers 1
# Resumable: finished steps and evaluations are skipped.
rows:
  - {name: plr200, continues: "runs/curriculum/runs/plr_s{seed}"}
seeds: [2024]
steps: 200000
run_name: "plr200_s{seed}"
workers: 1
level_sets:
  heldout_s9000: {args: [--shape, mixed, --count, "100", --seed, "9000"]}
eval:
  levels: []
  conditions:
    - {name: 10x100, levels: [levels/main, levels/gen1, levels/gen2], sets: 10, episodes: 100}
    - {name: heldout, levels: ["{sweep}/levels/heldout_s9000"], episodes: 100}
    - {name: noise15, levels: [levels/main], episodes: 100, noise: 0.15}
publish: docs/data/ablation
