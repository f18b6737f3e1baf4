# Shared settings of every arm of the curriculum experiment (docs/results.md, issue 6).
# NOT the paper's Table 1: the `fast` preset (learning rate 3e-4, 10 epochs: an update costs a
# third, so six 100k-step runs fit the machine) plus the two documented changes of
# examples/configs/tuned.yaml (reward x0.1, initial action std e^-1). Only the level source
# differs between arms: fixed levels/main, the ladder, or PLR.
ppo:
  log_std_init: -1.0
run: {n_envs: 2}
env:
  reward:
    scale: 0.1
