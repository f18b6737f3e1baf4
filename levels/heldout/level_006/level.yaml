format_version: 1
name: level_006
seed: 4000
corridor: {length: 14.0468, width: 6.0, height: 4.0, shade: 0.5727}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.0468
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5932, texture_seed: 173201321}
  passage: {shape: sphere, y: -0.7015, z: 1.3573, size: 2.2718}
  mesh: meshes/wall_00.obj
- x: 7.4076
  thickness: 0.3
  appearance: {shade: 0.3097, texture_seed: 254120247}
  passage: {shape: cube, y: -0.9118, z: 2.0791, size: 1.6203}
  mesh: meshes/wall_01.obj
- x: 11.4968
  thickness: 0.3
  appearance: {shade: 0.6782, texture_seed: 959623377}
  passage: {shape: sphere, y: -0.8297, z: 2.6619, size: 1.641}
  mesh: meshes/wall_02.obj
