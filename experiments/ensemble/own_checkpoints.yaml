# The ensemble screen, third part: one training run's own checkpoints as the ensemble, so that
# one seed gives one pilot: the mean action of the recipe run's checkpoints after updates 61,
# 74 and 86 (125k / 152k / 176k steps; run.snapshots of experiments/recipe/study.yaml) and its
# final.pt (200k), against the final pilot alone, per seed. An evaluation study (rows:
# policy:); the conditions of experiments/ensemble/study.yaml.
#   passnav sweep --config experiments/ensemble/own_checkpoints.yaml --out runs/ensemble_own
rows:
  - name: snapshots
    policy: ["runs/recipe/runs/control_s{seed}/checkpoints/update_0061.pt",
             "runs/recipe/runs/control_s{seed}/checkpoints/update_0074.pt",
             "runs/recipe/runs/control_s{seed}/checkpoints/update_0086.pt",
             "runs/recipe/runs/control_s{seed}/checkpoints/final.pt"]
  - {name: final, policy: "runs/recipe/runs/control_s{seed}/checkpoints/final.pt"}
seeds: [2025, 2026, 2027]
eval:
  levels: []
  conditions:
    - {name: first100, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout],
       episodes: 100, max_steps: auto}
    - {name: sets23, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout],
       episodes: 200, seed: 100, max_steps: auto}
