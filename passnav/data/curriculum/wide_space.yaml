# The wide space: every corridor the scripted teacher (closing time 1.5 s, blended look-ahead)
# flies >= 0.99 of the time, calm and with wind 1.0 m/s^2 and camera tilt 0.1 (the envelope,
# docs/data/envelope/, docs/levels.md "The wide space"). Package data: the corridors of the
# wide pilot and of levels/heldout_wide (which is drawn from the evaluation stream, never from
# a training stream).
shape: mixed               # cube and sphere passages, drawn per wall
walls: [1, 15]             # wall count drawn per level
spacing: [3.0, 6.0]        # centre-to-centre wall distance, m (the teacher fails most below 2.5)
passage_size: [1.05, 2.4]  # edge / diameter, m: a 1.05 m sphere in a 0.3 m wall opens 1.006 m
lateral_offset: [-1.5, 1.5]
vertical_offset: [-0.8, 0.8]
max_lateral_shift: null    # no bound on the shift between consecutive passages
max_vertical_shift: null
first_shade: random        # dark-first or light-first, per level (walls still alternate)
dark_band: [0.08, 0.36]
light_band: [0.58, 0.9]
corridor_shade: [0.4, 0.7]
textures: true
