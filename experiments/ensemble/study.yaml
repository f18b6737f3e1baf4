# The ensemble screen (2026-12-15; docs/history.md, "Ensembles"): does the mean action of
# several recipe pilots fly more corridors than one? An evaluation study (rows: policy:, no
# training): each row flies one ensemble, every pilot seeing the same frames, deterministic,
# episode k seeded k, each corridor's own step limit (max_steps: auto).
#   passnav sweep --config experiments/recipe/study.yaml --out runs/recipe --workers 1
#   passnav sweep --config experiments/ensemble/study.yaml --out runs/ensemble --workers 2
#   passnav report experiments/ensemble/report.yaml   # the table (docs/data/ensemble/summary.*)
# The recipe study keeps the checkpoints after updates 61, 74 and 86 (125k / 152k / 176k
# steps) that the own-checkpoint rows average; its third seed for them, 2027, is the recipe
# study with seeds: [2027]. The committed files (docs/data/ensemble/*.json) were written by the
# shell scripts this replaced (experiments/ensemble/run*.sh, evaluate_ensemble.py), one JSON
# per ensemble; a rerun writes RUN/eval_NAME.json per condition instead (report.yaml says
# how a source reads them).
rows:
  - name: seeds3  # the three recipe seeds' final pilots
    policy: [policies/plr_reward1_s2024/policy.pt, runs/recipe/runs/control_s2025/checkpoints/final.pt,
             runs/recipe/runs/control_s2026/checkpoints/final.pt]
  - name: pair_s2024_s2025
    policy: [policies/plr_reward1_s2024/policy.pt, runs/recipe/runs/control_s2025/checkpoints/final.pt]
  - name: pair_s2024_s2026
    policy: [policies/plr_reward1_s2024/policy.pt, runs/recipe/runs/control_s2026/checkpoints/final.pt]
  - name: pair_s2025_s2026
    policy: [runs/recipe/runs/control_s2025/checkpoints/final.pt,
             runs/recipe/runs/control_s2026/checkpoints/final.pt]
seeds: [0]  # unused by these rows (no {seed} in their paths): the folders are NAME_s0
eval:
  levels: []
  conditions:
    - {name: first100, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout],
       episodes: 100, max_steps: auto}
    - {name: sets23, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout],
       episodes: 200, seed: 100, max_steps: auto}  # episodes 100-299: the pilots' sets 2-3
    - {name: noise_0.05, levels: [levels/main], episodes: 100, noise: 0.05, max_steps: auto}
    - {name: noise_0.1, levels: [levels/main], episodes: 100, noise: 0.1, max_steps: auto}
    - {name: noise_0.15, levels: [levels/main], episodes: 100, noise: 0.15, max_steps: auto}
