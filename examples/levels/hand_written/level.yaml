# A level written by hand. Build its URDF, meshes and map with:
#   passnav levels build examples/levels/hand_written
# Coordinates in metres: x along the corridor, y lateral (left +), z up from the floor.
format_version: 1
name: hand_written
corridor: {length: 14.0, width: 6.0, height: 4.0, shade: 0.55}
start: {x: 0.0, y: [-0.3, 0.3], z: [1.8, 2.2]}
exit_x: 12.4
walls:
  - x: 4.0
    thickness: 0.3
    appearance: {shade: 0.25, texture_seed: 11}
    passage: {shape: cube, y: 0.8, z: 2.0, size: 2.0}
    mesh: meshes/wall_00.obj
  - x: 8.0
    thickness: 0.3
    appearance: {shade: 0.75, texture_seed: 12}
    passage: {shape: sphere, y: -0.4, z: 2.3, size: 2.2}
    mesh: meshes/wall_01.obj
  - x: 12.0
    thickness: 0.3
    appearance: {shade: 0.3}
    passage: {shape: cube, y: 0.2, z: 1.8, size: 1.8}
    mesh: meshes/wall_02.obj
