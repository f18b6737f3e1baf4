# Confirmation of the PPO recipe (issue: a pilot that flies any corridor; docs/results.md, "A
# pilot for any corridor from reward"): experiments/plr_reward1/config.yaml (PLR over generated
# 5-wall corridors, `fast` preset, action std e^-1, reward x 1) for its full 200k steps, three
# seeds, then deterministic evaluations: 3 x 100 on levels/main, gen1, gen2 and the held-out
# suite levels/heldout (step limit from each corridor's length), and 3 x 100 on levels/main at
# 5 / 10 / 15 % image noise (Table 4's success; `passnav noise-test` draws its action figures).
# The held-out success during training: run.snapshots keeps the checkpoint after updates
# 37 49 61 74 86 (~75k ... 176k steps), each evaluated 1 x 100 on levels/heldout (snap_uN).
#   passnav sweep --config experiments/recipe/study.yaml --out runs/recipe --workers 1
#   passnav report experiments/recipe/study.yaml  # the table: docs/data/recipe/summary.*
# Resumable: finished runs and evaluations are skipped, interrupted runs resume. Seed 2024's
# committed run is the plr_reward1 run (policies/plr_reward1_s2024: the same config and seed),
# evaluated by the shell script this replaced (noise in noise_3x100/robustness.json).
preset: fast
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
  run.snapshots: [37, 49, 61, 74, 86]  # the committed runs' snapshots/ (copies of last.pt)
rows:
  - {name: control, config: experiments/plr_reward1/config.yaml}
seeds: [2024, 2025, 2026]
workers: 1
eval:
  levels: []
  conditions:
    - {name: 3x100, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout], sets: 3,
       episodes: 100, max_steps: auto}
    - {name: noise_0.05_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.05}
    - {name: noise_0.1_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.1}
    - {name: noise_0.15_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.15}
    - {name: snap_u37, checkpoint: update_0037, levels: [levels/heldout], max_steps: auto}
    - {name: snap_u49, checkpoint: update_0049, levels: [levels/heldout], max_steps: auto}
    - {name: snap_u61, checkpoint: update_0061, levels: [levels/heldout], max_steps: auto}
    - {name: snap_u74, checkpoint: update_0074, levels: [levels/heldout], max_steps: auto}
    - {name: snap_u86, checkpoint: update_0086, levels: [levels/heldout], max_steps: auto}
    # does the run's own checkpoint choice help? best.pt (10 episodes of levels/main every 5
    # updates: success, then reward), 1 x 100 (was experiments/best_checkpoint/run.sh, whose
    # committed files are docs/data/best_checkpoint/sSEED_{sets,heldout}.json)
    - {name: best_1x100, checkpoint: best, levels: [levels/main, levels/gen1, levels/gen2,
       levels/heldout], max_steps: auto}
publish: docs/data/recipe
report:  # passnav report experiments/recipe/study.yaml -> docs/data/recipe/summary.*
  title: the recipe
  tests:  # issue 13's bars (minimum over seeds)
    - {name: main, eval: "3x100:levels/main", bar: 0.97}
    - {name: gen1, eval: "3x100:levels/gen1", bar: 0.97}
    - {name: gen2, eval: "3x100:levels/gen2", bar: 0.97}
    - {name: heldout, eval: "3x100:levels/heldout", bar: 0.95}
    - {name: noise_0.05, eval: "noise_0.05_3x100:levels/main", bar: 0.97, label: "main, noise 0.05"}
    - {name: noise_0.1, eval: "noise_0.1_3x100:levels/main", bar: 0.96, label: "main, noise 0.1"}
    - {name: noise_0.15, eval: "noise_0.15_3x100:levels/main", bar: 0.95, label: "main, noise 0.15"}
  weak_corridors: [main, gen1, gen2, heldout]
  breakdown: heldout
  over_training: heldout
  eval_title: "periodic eval, levels/main (10 episodes)"
  over_training_title: "levels/heldout during training (1 x 100; last: 3 x 100)"
