format_version: 1
name: level_013
seed: 5000
corridor: {length: 9.652, width: 6.0, height: 4.0, shade: 0.4485}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 7.652
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0916, texture_seed: 331511999}
  passage: {shape: cube, y: 0.788, z: 2.0156, size: 2.1567}
  mesh: meshes/wall_00.obj
- x: 7.102
  thickness: 0.3
  appearance: {shade: 0.7515, texture_seed: 1991697641}
  passage: {shape: sphere, y: 0.7838, z: 1.3665, size: 1.591}
  mesh: meshes/wall_01.obj
