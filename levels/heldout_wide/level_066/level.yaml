format_version: 1
name: level_066
seed: 5000
corridor: {length: 10.6627, width: 6.0, height: 4.0, shade: 0.5743}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 8.6627
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6354, texture_seed: 722550333}
  passage: {shape: sphere, y: 1.2278, z: 2.7083, size: 1.7689}
  mesh: meshes/wall_00.obj
- x: 8.1127
  thickness: 0.3
  appearance: {shade: 0.3471, texture_seed: 160064765}
  passage: {shape: sphere, y: 1.3075, z: 1.5514, size: 2.0334}
  mesh: meshes/wall_01.obj
