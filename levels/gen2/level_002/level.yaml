format_version: 1
name: level_002
seed: 3000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1311, texture_seed: 1873382246}
  passage: {shape: sphere, y: -0.2451, z: 1.27, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6582, texture_seed: 1644180225}
  passage: {shape: sphere, y: -1.3429, z: 1.7437, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3091, texture_seed: 997541785}
  passage: {shape: sphere, y: -0.5779, z: 2.2714, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6664, texture_seed: 1376735576}
  passage: {shape: sphere, y: -1.4736, z: 1.7344, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1243, texture_seed: 1062933122}
  passage: {shape: sphere, y: -1.4141, z: 1.4205, size: 2.0}
  mesh: meshes/wall_04.obj
