format_version: 1
name: level_064
seed: 4000
corridor: {length: 35.5903, width: 6.0, height: 4.0, shade: 0.5065}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.5903
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1584, texture_seed: 385719919}
  passage: {shape: cube, y: -0.8782, z: 1.6583, size: 1.7223}
  mesh: meshes/wall_00.obj
- x: 8.307
  thickness: 0.3
  appearance: {shade: 0.7961, texture_seed: 2092497749}
  passage: {shape: sphere, y: -0.8716, z: 1.8645, size: 1.6707}
  mesh: meshes/wall_01.obj
- x: 12.6493
  thickness: 0.3
  appearance: {shade: 0.1577, texture_seed: 150376697}
  passage: {shape: sphere, y: -1.1449, z: 2.0727, size: 2.0544}
  mesh: meshes/wall_02.obj
- x: 17.1076
  thickness: 0.3
  appearance: {shade: 0.801, texture_seed: 663168727}
  passage: {shape: sphere, y: -1.449, z: 1.3182, size: 1.6587}
  mesh: meshes/wall_03.obj
- x: 21.0852
  thickness: 0.3
  appearance: {shade: 0.2053, texture_seed: 2074012889}
  passage: {shape: cube, y: -0.3893, z: 2.0066, size: 2.2312}
  mesh: meshes/wall_04.obj
- x: 24.2277
  thickness: 0.3
  appearance: {shade: 0.8468, texture_seed: 1810763058}
  passage: {shape: cube, y: 0.2609, z: 1.4922, size: 2.0503}
  mesh: meshes/wall_05.obj
- x: 29.2209
  thickness: 0.3
  appearance: {shade: 0.324, texture_seed: 1683549341}
  passage: {shape: sphere, y: -0.0039, z: 2.1081, size: 1.8415}
  mesh: meshes/wall_06.obj
- x: 33.0403
  thickness: 0.3
  appearance: {shade: 0.7101, texture_seed: 1996500209}
  passage: {shape: cube, y: -1.0853, z: 1.487, size: 2.1163}
  mesh: meshes/wall_07.obj
