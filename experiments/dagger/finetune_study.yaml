# Phase 3 of the pilot (docs/history.md, "PPO fine-tuning of a DAgger student"): PPO from reward
# on top of the seed-2024 DAgger student (experiments/dagger/finetune.yaml: 20k env steps, the
# fast PPO settings on random whole-space corridors, two updates of critic warm-up, an anchor to
# the student decaying over 8 updates), then the screening evaluation: 3 x 100 deterministic
# episodes on levels/gen1, gen2 and levels/heldout. The student is the DAgger screen's blend
# run: first `passnav sweep --config experiments/dagger/screen.yaml --out runs/dagger`.
#   passnav sweep --config experiments/dagger/finetune_study.yaml --out runs/dagger_finetune \
#     --workers 1
# Resumable: finished runs and evaluations are skipped, interrupted runs resume.
preset: fast
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
rows:
  - {name: finetune, config: experiments/dagger/finetune.yaml,
     overrides: {run.init: runs/dagger/runs/blend_s2024/checkpoints/final.pt}}
seeds: [2024]
workers: 1
eval:
  levels: []
  conditions:
    - {name: screen, levels: [levels/gen1, levels/gen2, levels/heldout], sets: 3,
       episodes: 100}
publish: docs/data/dagger
