# The quadrotor pilot at twice the speed (issue 39): the dagger_quad recipe (issue 35's,
# `passnav train --curriculum --drone quadrotor`) with env.drone.speed_scale 2: 0.8 m/s
# forward, up to 1.2 m/s across, each action held 0.25 s (the same path per action and the
# same frames per metre as K = 1; the accelerations needed four times as large). The teacher
# is the same law at K = 2 (closing time 1.5 / K), checked on every training corridor with
# wind 1.0. Three seeds; each final pilot, evaluated deterministically (3 x 100 a set):
#   main, gen1, gen2 and levels/heldout at K = 2, calm; levels/heldout and main with wind
#   gusts of 1.0 m/s^2 at K = 2; and zero-shot at K = 1 (main, levels/heldout).
# The shipped seed is picked on the runs' own validation corridors (passnav ship),
# never on levels/heldout.
#   passnav sweep --config experiments/speed/pilot_k2.yaml --out runs/pilot_k2 --workers 1
#   passnav report experiments/speed/pilot_k2.yaml  # docs/data/speed_scale/pilot_k2/summary.*
preset: dagger_quad
base:
  env.drone.speed_scale: 2.0
seeds: [2024, 2025, 2026]
run_name: "s{seed}"
workers: 1
eval:
  levels: []
  conditions:
    - {name: 3x100, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
    - {name: wind_3x100, wind: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
    - {name: k1_3x100, speed: 1.0, sets: 3, episodes: 100,
       levels: [levels/main, levels/heldout]}
publish: docs/data/speed_scale/pilot_k2
report:
  title: the quadrotor pilot at speed x2 (DAgger, 3 x 100 a set)
  tests:  # the issue's bars (minimum over seeds)
    - {name: main, eval: "3x100:levels/main", bar: 0.99}
    - {name: gen1, eval: "3x100:levels/gen1"}
    - {name: gen2, eval: "3x100:levels/gen2"}
    - {name: heldout, eval: "3x100:levels/heldout", bar: 0.95}
    - {name: heldout_wind, eval: "wind_3x100:levels/heldout", label: "heldout\nwind 1.0"}
    - {name: main_wind, eval: "wind_3x100:levels/main", label: "main\nwind 1.0"}
    - {name: k1_main, eval: "k1_3x100:levels/main", label: "main\nat K = 1"}
    - {name: k1_heldout, eval: "k1_3x100:levels/heldout", label: "heldout\nat K = 1"}
  weak_corridors: [main, gen1, gen2, heldout]
  breakdown: heldout
  eval_title: "validation: 20 training-stream corridors"
