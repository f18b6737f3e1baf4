# One quadrotor pilot at four times the speed (issue 39, item 4), reported as found: the
# dagger_quad recipe at env.drone.speed_scale 4 (1.6 m/s forward, each action 0.125 s) with
# the teacher's closing time set to 4.0 (flown as 4.0 / K = 1.0 s, the quadrotor's velocity
# rise time: the path-invariant 1.5 / K = 0.375 s outruns its velocity loop and flies 0.10 of
# levels/heldout; with 1.0 s it flies 0.99, passnav analyze speed --closing-time 4.0).
# One seed, evaluated deterministically, 3 x 100 a set, on main, gen1, gen2 and
# levels/heldout at K = 4, calm.
#   passnav sweep --config experiments/speed/pilot_k4.yaml --out runs/pilot_k4 --workers 1
#   passnav report experiments/speed/pilot_k4.yaml  # docs/data/speed_scale/pilot_k4/summary.*
preset: dagger_quad
base:
  env.drone.speed_scale: 4.0
  dagger.teacher.closing_time: 4.0
seeds: [2024]
run_name: "s{seed}"
workers: 1
eval:
  levels: []
  conditions:
    - {name: 3x100, sets: 3, episodes: 100,
       levels: [levels/main, levels/gen1, levels/gen2, levels/heldout]}
publish: docs/data/speed_scale/pilot_k4
report:
  title: one quadrotor pilot at speed x4 (DAgger, teacher closing time 1 s; 3 x 100 a set)
  tests:
    - {name: main, eval: "3x100:levels/main"}
    - {name: gen1, eval: "3x100:levels/gen1"}
    - {name: gen2, eval: "3x100:levels/gen2"}
    - {name: heldout, eval: "3x100:levels/heldout"}
  eval_title: "validation: 20 training-stream corridors"
