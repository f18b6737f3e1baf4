format_version: 1
name: level_085
seed: 4000
corridor: {length: 12.3293, width: 6.0, height: 4.0, shade: 0.665}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 10.3293
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.896, texture_seed: 935113272}
  passage: {shape: cube, y: 1.2958, z: 2.1914, size: 2.0797}
  mesh: meshes/wall_00.obj
- x: 6.6044
  thickness: 0.3
  appearance: {shade: 0.2392, texture_seed: 334841730}
  passage: {shape: cube, y: 0.7509, z: 2.5314, size: 1.9129}
  mesh: meshes/wall_01.obj
- x: 9.7793
  thickness: 0.3
  appearance: {shade: 0.5956, texture_seed: 358886263}
  passage: {shape: sphere, y: 0.4935, z: 2.4833, size: 2.0452}
  mesh: meshes/wall_02.obj
