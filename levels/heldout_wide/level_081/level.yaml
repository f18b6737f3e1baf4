format_version: 1
name: level_081
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.4689}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8518, texture_seed: 513397255}
  passage: {shape: cube, y: -1.3991, z: 2.3569, size: 1.7067}
  mesh: meshes/wall_00.obj
