format_version: 1
name: level_196
seed: 5000
corridor: {length: 35.9926, width: 6.0, height: 4.0, shade: 0.4128}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.9926
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.306, texture_seed: 1826633247}
  passage: {shape: cube, y: 0.3395, z: 2.4146, size: 1.5704}
  mesh: meshes/wall_00.obj
- x: 6.7636
  thickness: 0.3
  appearance: {shade: 0.8915, texture_seed: 1480880067}
  passage: {shape: cube, y: -1.1925, z: 1.339, size: 1.4716}
  mesh: meshes/wall_01.obj
- x: 12.0039
  thickness: 0.3
  appearance: {shade: 0.336, texture_seed: 30177976}
  passage: {shape: sphere, y: -0.7636, z: 2.4582, size: 1.4839}
  mesh: meshes/wall_02.obj
- x: 16.5303
  thickness: 0.3
  appearance: {shade: 0.6556, texture_seed: 1524407359}
  passage: {shape: sphere, y: -1.0089, z: 2.2055, size: 1.1439}
  mesh: meshes/wall_03.obj
- x: 20.9229
  thickness: 0.3
  appearance: {shade: 0.2224, texture_seed: 571383757}
  passage: {shape: sphere, y: -0.5412, z: 2.1956, size: 2.3636}
  mesh: meshes/wall_04.obj
- x: 24.3231
  thickness: 0.3
  appearance: {shade: 0.6751, texture_seed: 1113338072}
  passage: {shape: sphere, y: 0.4491, z: 2.0863, size: 1.7739}
  mesh: meshes/wall_05.obj
- x: 28.7558
  thickness: 0.3
  appearance: {shade: 0.3558, texture_seed: 105539761}
  passage: {shape: sphere, y: 0.3171, z: 1.7186, size: 2.3336}
  mesh: meshes/wall_06.obj
- x: 33.4426
  thickness: 0.3
  appearance: {shade: 0.7702, texture_seed: 437893685}
  passage: {shape: cube, y: 1.2243, z: 2.0731, size: 1.7867}
  mesh: meshes/wall_07.obj
