# The ensemble screen's table (docs/history.md, "Ensembles"): single recipe pilots against
# the mean action of two and of three of them, a run's best.pt, and a run's own checkpoints as
# the ensemble, on the same episodes (deterministic, episode k seeded k): columns SET are
# episodes 0-99, SET_300 episodes 0-299 where all of them were flown (the single pilots' three
# sets; a screen file of episodes 0-99 joined with its _sets23 file of episodes 100-299).
# The screen's files were written by the shell scripts experiments/ensemble/study.yaml and
# own_checkpoints.yaml replaced (one JSON per ensemble); a rerun of those studies writes
# RUN/eval_first100.json and eval_sets23.json, which a source reads as
# files: {all: [eval_first100.json, eval_sets23.json]}.
#   passnav report experiments/ensemble/report.yaml   # docs/data/ensemble/summary.*
publish: docs/data/ensemble
report:
  title: Mean action of several pilots vs each alone
  breakdown: heldout_300
  tests:
    - {name: main, eval: "all:levels/main", episodes: 100}
    - {name: gen1, eval: "all:levels/gen1", episodes: 100}
    - {name: gen2, eval: "all:levels/gen2", episodes: 100}
    - {name: heldout, eval: "all:levels/heldout", episodes: 100}
    - {name: main_300, eval: "all:levels/main", episodes: 300}
    - {name: gen1_300, eval: "all:levels/gen1", episodes: 300}
    - {name: gen2_300, eval: "all:levels/gen2", episodes: 300}
    - {name: heldout_300, eval: "all:levels/heldout", episodes: 300}
    - {name: noise_0.05, eval: "noise:levels/main", noise: 0.05, episodes: 100}
    - {name: noise_0.1, eval: "noise:levels/main", noise: 0.1, episodes: 100}
    - {name: noise_0.15, eval: "noise:levels/main", noise: 0.15, episodes: 100}
  sources:
    - {row: "final, alone", runs: ["docs/data/recipe/control_s*"],
       files: {all: [eval_3x100.json], noise: [eval_noise_0.05_3x100.json, eval_noise_0.1_3x100.json,
                                                eval_noise_0.15_3x100.json]}}
    - {row: "final, alone", runs: [docs/data/ensemble], seed: 2027,
       files: {all: [final_s2027.json, final_s2027_sets23.json]}}
    - {row: "best.pt", runs: [docs/data/best_checkpoint], seed: 2025,
       files: {all: [s2025_sets.json, s2025_heldout.json]}}
    - {row: "best.pt", runs: [docs/data/best_checkpoint], seed: 2026,
       files: {all: [s2026_sets.json, s2026_heldout.json]}}
    - {row: "own 125k/152k/176k/200k", runs: [docs/data/ensemble], seed: 2025,
       files: {all: [snapshots_s2025.json, snapshots_s2025_sets23.json]}}
    - {row: "own 125k/152k/176k/200k", runs: [docs/data/ensemble], seed: 2026,
       files: {all: [snapshots_s2026.json, snapshots_s2026_sets23.json]}}
    - {row: "own 131k/152k/176k/200k", runs: [docs/data/ensemble], seed: 2027,
       files: {all: [snapshots_s2027.json, snapshots_s2027_sets23.json]}}
    - {row: "s2024+s2025", runs: [docs/data/ensemble], files: {all: [pair_s2024_s2025.json]}}
    - {row: "s2024+s2026", runs: [docs/data/ensemble], files: {all: [pair_s2024_s2026.json]}}
    - {row: "s2025+s2026", runs: [docs/data/ensemble], files: {all: [pair_s2025_s2026.json]}}
    - row: "s2024+s2025+s2026"
      runs: [docs/data/ensemble]
      files:
        all: [seeds3_sets.json, seeds3_heldout.json, seeds3_sets23.json]
        noise: [seeds3_noise0.05.json, seeds3_noise0.1.json, seeds3_noise0.15.json]
