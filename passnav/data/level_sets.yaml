# The shipped level sets and the exact `passnav generate` options that reproduce them
# byte for byte (tests/test_shipped_levels.py checks this). This file is package data
# (passnav/data/level_sets.yaml; the checkout's levels.yaml links here): a checkout keeps the
# sets in levels/NAME (`python scripts/make_levels.py`), an installed package generates a set
# into the user cache on first use of `levels/NAME` (see passnav/levels/shipped.py).
main:   # the training set: 20 corridors, cube passages
  args: [--shape, cube, --count, "20", --seed, "1000"]
gen1:   # generalization test 1: held-out corridors, passages moved (seeds never used in main)
  args: [--shape, cube, --count, "20", --seed, "2000"]
gen2:   # generalization test 2: held-out corridors, passages moved and spherical
  args: [--shape, sphere, --count, "20", --seed, "3000"]
heldout:  # the held-out suite of the generator's whole space: 100 corridors of 3-8 walls 3-5 m
  # apart, 1.6-2.4 m cube and sphere passages over the full offset ranges, random shade order,
  # bands and corridor shade. Never trained on: training levels come from the training seed
  # stream (passnav.levels.generator.layout), which cannot produce these. No maps (size).
  args: [--shape, mixed, --count, "100", --seed, "4000", --walls, "3-8", --spacing, "3", "5",
         --passage-size, "1.6", "2.4", --first-shade, random, --dark-band, "0.08", "0.36",
         --light-band, "0.58", "0.9", --corridor-shade, "0.4", "0.7", --no-map]
heldout_wide:  # the held-out suite of the wide space (passnav/data/curriculum/wide_space.yaml):
  # 200 corridors of 1-15 walls 3-6 m apart, 1.05-2.4 m cube and sphere passages over the full
  # offset ranges with no bound on consecutive shifts. The evaluation stream (seed 5000), which
  # no training stream can produce. No maps (size).
  args: [--shape, mixed, --count, "200", --seed, "5000", --walls, "1-15", --spacing, "3", "6",
         --passage-size, "1.05", "2.4", --max-lateral-shift, none, --max-vertical-shift, none,
         --first-shade, random, --dark-band, "0.08", "0.36", --light-band, "0.58", "0.9",
         --corridor-shade, "0.4", "0.7", --no-map]
