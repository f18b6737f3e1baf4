# Confirmation of the DAgger pilot (issue: a camera pilot taught by a privileged teacher;
# docs/results.md, "A camera pilot taught by a privileged teacher"): the `dagger_pilot` preset
# exactly as a user trains it (`passnav train --curriculum`: DAgger from the scripted teacher,
# 80k env steps), three seeds, each final pilot evaluated deterministically:
#   10 x 100 on levels/main, gen1, gen2 and levels/heldout (the training env's step limit);
#   3 x 100 on levels/heldout with wind gusts 1.0 m/s^2 and camera tilt 0.1 rad/(m/s^2);
#   3 x 100 on levels/main at 5 / 10 / 15 % image noise (Table 4's success; `passnav
#   noise-test` draws its action figures: the committed noise_3x100/ folders).
#   passnav sweep --config experiments/dagger/confirm.yaml --out runs/pilot --workers 1
#   passnav report experiments/dagger/confirm.yaml  # the table: docs/data/pilot/summary.*
# Resumable: finished runs and evaluations are skipped, interrupted runs resume. Seed 2024's
# committed run is the DAgger screen's blend arm (experiments/dagger/blend.yaml: the same
# settings). The committed runs were evaluated by the shell script this replaced
# (wind_tilt_3x100.json, noise_3x100/robustness.json; the study writes eval_wind_tilt_3x100.*,
# eval_noise_*; the report reads both).
preset: dagger_pilot
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
seeds: [2024, 2025, 2026]
run_name: "s{seed}"
workers: 1
eval:
  levels: []
  conditions:
    - {name: 10x100, levels: [levels/main, levels/gen1, levels/gen2, levels/heldout], sets: 10,
       episodes: 100}
    - {name: wind_tilt_3x100, levels: [levels/heldout], sets: 3, episodes: 100, wind: 1.0,
       tilt: 0.1}
    - {name: noise_0.05_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.05}
    - {name: noise_0.1_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.1}
    - {name: noise_0.15_3x100, levels: [levels/main], sets: 3, episodes: 100, noise: 0.15}
publish: docs/data/pilot
report:  # passnav report experiments/dagger/confirm.yaml -> docs/data/pilot/summary.*
  title: the DAgger pilot
  tests:  # the teacher issue's bars (minimum over seeds)
    - {name: main, eval: "10x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "10x100:levels/gen1", bar: 0.99}
    - {name: gen2, eval: "10x100:levels/gen2", bar: 0.99}
    - {name: heldout, eval: "10x100:levels/heldout", bar: 0.97}
    - {name: noise_0.05, eval: "noise_0.05_3x100:levels/main", bar: 0.98, label: "main, noise 0.05"}
    - {name: noise_0.1, eval: "noise_0.1_3x100:levels/main", bar: 0.97, label: "main, noise 0.1"}
    - {name: noise_0.15, eval: "noise_0.15_3x100:levels/main", bar: 0.96, label: "main, noise 0.15"}
    - {name: heldout_wind_tilt, eval: "wind_tilt_3x100:levels/heldout", bar: 0.95,
       label: "heldout\nwind+tilt"}
  weak_corridors: [main, gen1, gen2, heldout]
  breakdown: heldout
  eval_title: "validation: 20 training-stream corridors"
