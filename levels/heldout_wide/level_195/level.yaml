format_version: 1
name: level_195
seed: 5000
corridor: {length: 38.6887, width: 6.0, height: 4.0, shade: 0.495}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 36.6887
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1158, texture_seed: 987199257}
  passage: {shape: sphere, y: -0.0637, z: 1.6264, size: 1.3527}
  mesh: meshes/wall_00.obj
- x: 9.0941
  thickness: 0.3
  appearance: {shade: 0.6134, texture_seed: 250314344}
  passage: {shape: cube, y: 1.4094, z: 1.8285, size: 1.4439}
  mesh: meshes/wall_01.obj
- x: 13.8656
  thickness: 0.3
  appearance: {shade: 0.358, texture_seed: 439380198}
  passage: {shape: cube, y: -1.3034, z: 2.7101, size: 1.8915}
  mesh: meshes/wall_02.obj
- x: 17.0465
  thickness: 0.3
  appearance: {shade: 0.737, texture_seed: 963102387}
  passage: {shape: sphere, y: -1.1651, z: 1.8085, size: 1.0682}
  mesh: meshes/wall_03.obj
- x: 22.7209
  thickness: 0.3
  appearance: {shade: 0.3554, texture_seed: 34211778}
  passage: {shape: sphere, y: 0.7346, z: 1.9066, size: 2.2565}
  mesh: meshes/wall_04.obj
- x: 25.8077
  thickness: 0.3
  appearance: {shade: 0.7775, texture_seed: 2073922639}
  passage: {shape: sphere, y: -0.7138, z: 1.6899, size: 2.0242}
  mesh: meshes/wall_05.obj
- x: 31.6034
  thickness: 0.3
  appearance: {shade: 0.3199, texture_seed: 1384617014}
  passage: {shape: cube, y: -0.2164, z: 2.1613, size: 2.3823}
  mesh: meshes/wall_06.obj
- x: 36.1387
  thickness: 0.3
  appearance: {shade: 0.7041, texture_seed: 1407531671}
  passage: {shape: cube, y: -1.0882, z: 1.2175, size: 1.5182}
  mesh: meshes/wall_07.obj
