# The shipped level sets and the exact `passnav generate` options that reproduce them
# byte for byte (`make levels`; tests/test_shipped_levels.py checks this; output: levels/NAME).
main:   # the training set: 20 corridors, cube passages
  args: [--shape, cube, --count, "20", --seed, "1000"]
gen1:   # generalization test 1: held-out corridors, passages moved (seeds never used in main)
  args: [--shape, cube, --count, "20", --seed, "2000"]
gen2:   # generalization test 2: held-out corridors, passages moved and spherical
  args: [--shape, sphere, --count, "20", --seed, "3000"]
