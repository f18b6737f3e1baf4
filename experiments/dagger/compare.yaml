# One comparison on the same episodes (seed 0, episodes 0-299 of each set: the first three
# sets of 100, deterministic): the scripted teacher, the DAgger students (confirm.yaml), a
# student fine-tuned with PPO (finetune_study.yaml) and PPO from scratch (the recipe,
# experiments/recipe/study.yaml), per seed, with env steps and training minutes (the sum of
# each run's logged collection and update phases, wall clock: it grows when runs share the
# cores; the fine-tuned row counts its PPO phase only, the student's is its own row).
#   passnav report experiments/dagger/compare.yaml   # docs/data/pilot/comparison.*
publish: docs/data/pilot
report:
  title: Teacher, DAgger students, fine-tuning and PPO on the same 300 episodes
  file: comparison
  training: true
  tests:
    - {name: main, eval: "sets:levels/main", episodes: 300}
    - {name: gen1, eval: "sets:levels/gen1", episodes: 300}
    - {name: gen2, eval: "sets:levels/gen2", episodes: 300}
    - {name: heldout, eval: "sets:levels/heldout", episodes: 300}
  sources:
    - {row: "teacher (scripted, privileged)", runs: [docs/data/teachers],
       files: {sets: [eval_3x100_teacher.json]}}
    - {row: "DAgger student (pilot)", runs: ["docs/data/pilot/s[0-9]*"],
       files: {sets: [eval_10x100.json]}}
    - {row: "student + PPO fine-tuning", runs: ["docs/data/dagger/finetune_s*"],
       files: {sets: [eval_screen.json]}}
    - {row: "PPO from scratch (recipe)", runs: ["docs/data/recipe/control_s*"],
       files: {sets: [eval_3x100.json]}}
