# The DAgger screen (issue: a camera pilot taught by a privileged teacher): the base arm
# (experiments/dagger/base.yaml: the scripted teacher with the soft gain, 80k env steps, noise,
# wind and tilt per episode) and ONE change, the blending look-ahead (blend.yaml); one seed;
# then 3 x 100 deterministic episodes on levels/gen1, levels/gen2 and levels/heldout (the
# step limit of the pilot's training env). Results: docs/results.md ("The DAgger pilot"),
# docs/data/dagger/NAME_sSEED/.
#   passnav sweep --config experiments/dagger/screen.yaml --out runs/dagger --workers 1
# Resumable: finished runs and evaluations are skipped, interrupted runs resume.
preset: paper        # each arm's YAML sets algo: dagger and every DAgger setting
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
rows:
  - {name: base, config: experiments/dagger/base.yaml}
  - {name: blend, config: experiments/dagger/blend.yaml}
seeds: [2024]
workers: 1
eval:
  levels: []
  conditions:
    - {name: screen, levels: [levels/gen1, levels/gen2, levels/heldout], sets: 3,
       episodes: 100}
publish: docs/data/dagger
report:  # passnav report experiments/dagger/screen.yaml -> docs/data/dagger/summary.*
  title: "the DAgger screen: 80k steps, one seed, 3 x 100"
  tests:
    - {name: gen1, eval: "screen:levels/gen1"}
    - {name: gen2, eval: "screen:levels/gen2"}
    - {name: heldout, eval: "screen:levels/heldout"}
  baseline: base
  breakdown: heldout
  eval_title: "validation: 20 training-stream corridors"
