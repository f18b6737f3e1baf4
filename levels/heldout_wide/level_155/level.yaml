format_version: 1
name: level_155
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.4434}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7821, texture_seed: 2024235180}
  passage: {shape: cube, y: -0.1961, z: 2.4167, size: 1.2906}
  mesh: meshes/wall_00.obj
