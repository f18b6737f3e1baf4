# Issue 4: PLR + reward x1 (experiments/plr_reward1/config.yaml: the curriculum experiment's PLR
# arm with the ablation's best fixed-level settings), 200k env steps, then the issue's
# deterministic evaluation: levels/main, gen1, gen2 over 10 sets x 100 episodes, and 1 x 100 on
# the curriculum experiment's 100 held-out corridors (seed 9000). Seed 2024 is shipped as
# policies/plr_reward1_s2024; seed 2025's files are docs/data/ablation/plr_reward1_s2025.
#   passnav sweep --config experiments/plr_reward1/study.yaml --out runs/plr_reward1 --workers 1
# Resumable: finished runs and evaluations are skipped, interrupted runs resume.
preset: fast
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
rows:
  - {name: plr_reward1, config: experiments/plr_reward1/config.yaml}
seeds: [2024, 2025]
workers: 1
level_sets:
  heldout_s9000: {args: [--shape, mixed, --count, "100", --seed, "9000"]}
eval:
  levels: []
  conditions:
    - {name: 10x100, levels: [levels/main, levels/gen1, levels/gen2], sets: 10, episodes: 100}
    - {name: heldout, levels: ["{sweep}/levels/heldout_s9000"], episodes: 100}
publish: docs/data/ablation
