format_version: 1
name: level_036
seed: 4000
corridor: {length: 22.2839, width: 6.0, height: 4.0, shade: 0.5587}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.2839
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6599, texture_seed: 425845651}
  passage: {shape: cube, y: -1.3979, z: 1.6645, size: 1.8931}
  mesh: meshes/wall_00.obj
- x: 8.0851
  thickness: 0.3
  appearance: {shade: 0.1418, texture_seed: 1297224258}
  passage: {shape: cube, y: -1.0708, z: 1.3728, size: 2.1342}
  mesh: meshes/wall_01.obj
- x: 12.6373
  thickness: 0.3
  appearance: {shade: 0.6605, texture_seed: 987000384}
  passage: {shape: sphere, y: -0.53, z: 1.3881, size: 1.9298}
  mesh: meshes/wall_02.obj
- x: 16.0998
  thickness: 0.3
  appearance: {shade: 0.1344, texture_seed: 1199023051}
  passage: {shape: cube, y: 0.1947, z: 2.0577, size: 1.9059}
  mesh: meshes/wall_03.obj
- x: 19.7339
  thickness: 0.3
  appearance: {shade: 0.7889, texture_seed: 669373300}
  passage: {shape: cube, y: -0.1619, z: 2.6209, size: 2.2258}
  mesh: meshes/wall_04.obj
