# The generator's whole space: every option `passnav generate` offers, over ranges a user
# would reasonably ask for. Package data: the default corridors of `passnav train --algo dagger`
# (and the `pilot` preset); experiments/whole_space/generator.yaml links here.
shape: mixed               # cube and sphere passages, drawn per wall
walls: [3, 8]              # wall count drawn per level
spacing: [3.0, 5.0]        # centre-to-centre wall distance, m
passage_size: [1.6, 2.4]   # edge / diameter, m, for the 0.5 m drone
lateral_offset: [-1.5, 1.5]
vertical_offset: [-0.8, 0.8]
max_lateral_shift: 1.2
max_vertical_shift: 0.8
first_shade: random        # dark-first or light-first, per level (walls still alternate)
dark_band: [0.08, 0.36]
light_band: [0.58, 0.9]
corridor_shade: [0.4, 0.7]
textures: true
