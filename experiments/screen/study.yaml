# The PPO screen (issue: a pilot that flies any corridor): each candidate is ONE change
# against the control (experiments/plr_reward1/config.yaml: PLR over generated corridors, fast
# preset, action std e^-1, reward x1), 100k env steps, one seed; then the screening
# evaluation: 3 x 100 deterministic episodes on levels/gen1, levels/gen2 and the held-out
# suite levels/heldout, each corridor's own step limit. Results in docs/results.md's history
# (docs/history.md, "Screening") and docs/data/screening/NAME_sSEED/.
#   passnav sweep --config experiments/screen/study.yaml --out runs/screen --workers 1
#   passnav report experiments/screen/study.yaml  # the table: docs/data/screening/summary.*
# Resumable: finished runs and evaluations are skipped, interrupted runs resume.
preset: fast
base:  # the flight the committed runs had (passnav.sim.drone.LEGACY_FLIGHT); drop for today's
  env.drone.physics_hz: 240
  env.drone.response: euler
rows:
  - {name: control, config: experiments/plr_reward1/config.yaml,
     overrides: {env.max_steps: 150}}  # the control ran with the 5-wall limit of its day
  - {name: whole_space, config: experiments/whole_space/config.yaml}
  - {name: drac, config: experiments/screen/drac.yaml}
  - {name: norm_return, config: experiments/screen/norm_return.yaml}
  - {name: separate_critic, config: experiments/screen/separate_critic.yaml}
  - {name: wall_range, config: experiments/screen/wall_range.yaml}
seeds: [2024]
steps: 100000
workers: 1
eval:
  levels: []
  conditions:
    - {name: screen, levels: [levels/gen1, levels/gen2, levels/heldout], sets: 3,
       episodes: 100, max_steps: auto}
publish: docs/data/screening
report:  # passnav report experiments/screen/study.yaml -> docs/data/screening/summary.*
  title: "screening: 100k steps, one seed, 3 x 100"
  tests:
    - {name: gen1, eval: "screen:levels/gen1"}
    - {name: gen2, eval: "screen:levels/gen2"}
    - {name: heldout, eval: "screen:levels/heldout", label: "held-out (whole space)"}
  baseline: control
  breakdown: heldout
  eval_title: "periodic eval, levels/main (10 episodes)"
