format_version: 1
name: level_000
seed: 1
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3101, texture_seed: 74845286}
  passage: {shape: cube, y: 0.0, z: 2.0, size: 2.0}
  mesh: meshes/wall_00.obj
