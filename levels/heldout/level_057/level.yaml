format_version: 1
name: level_057
seed: 4000
corridor: {length: 14.9628, width: 6.0, height: 4.0, shade: 0.698}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.9628
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3148, texture_seed: 409679774}
  passage: {shape: sphere, y: 0.8404, z: 2.3346, size: 2.282}
  mesh: meshes/wall_00.obj
- x: 8.1178
  thickness: 0.3
  appearance: {shade: 0.7374, texture_seed: 1498906597}
  passage: {shape: sphere, y: -0.1955, z: 2.1064, size: 1.6427}
  mesh: meshes/wall_01.obj
- x: 12.4128
  thickness: 0.3
  appearance: {shade: 0.3534, texture_seed: 536166456}
  passage: {shape: cube, y: 0.4114, z: 1.555, size: 2.314}
  mesh: meshes/wall_02.obj
