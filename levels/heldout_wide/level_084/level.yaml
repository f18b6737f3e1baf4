format_version: 1
name: level_084
seed: 5000
corridor: {length: 49.4134, width: 6.0, height: 4.0, shade: 0.558}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.4134
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.314, texture_seed: 792045506}
  passage: {shape: cube, y: 0.0721, z: 1.8716, size: 1.437}
  mesh: meshes/wall_00.obj
- x: 9.3458
  thickness: 0.3
  appearance: {shade: 0.8692, texture_seed: 471822115}
  passage: {shape: cube, y: 1.0414, z: 1.8908, size: 1.6976}
  mesh: meshes/wall_01.obj
- x: 14.0835
  thickness: 0.3
  appearance: {shade: 0.188, texture_seed: 1810219506}
  passage: {shape: sphere, y: -1.4252, z: 2.4209, size: 1.9982}
  mesh: meshes/wall_02.obj
- x: 17.8086
  thickness: 0.3
  appearance: {shade: 0.6636, texture_seed: 1888637167}
  passage: {shape: cube, y: 0.6411, z: 2.048, size: 2.2788}
  mesh: meshes/wall_03.obj
- x: 22.0376
  thickness: 0.3
  appearance: {shade: 0.3374, texture_seed: 1380923561}
  passage: {shape: sphere, y: 0.0769, z: 1.6715, size: 1.7654}
  mesh: meshes/wall_04.obj
- x: 26.9411
  thickness: 0.3
  appearance: {shade: 0.8804, texture_seed: 1115201291}
  passage: {shape: sphere, y: -0.3209, z: 1.7454, size: 1.0552}
  mesh: meshes/wall_05.obj
- x: 30.4613
  thickness: 0.3
  appearance: {shade: 0.2141, texture_seed: 56482947}
  passage: {shape: sphere, y: 0.2144, z: 2.1363, size: 1.7754}
  mesh: meshes/wall_06.obj
- x: 34.8443
  thickness: 0.3
  appearance: {shade: 0.8449, texture_seed: 1719195579}
  passage: {shape: sphere, y: 0.4616, z: 1.4608, size: 1.2436}
  mesh: meshes/wall_07.obj
- x: 39.5724
  thickness: 0.3
  appearance: {shade: 0.2406, texture_seed: 493114145}
  passage: {shape: sphere, y: -0.9793, z: 2.5172, size: 1.1235}
  mesh: meshes/wall_08.obj
- x: 42.9642
  thickness: 0.3
  appearance: {shade: 0.6261, texture_seed: 888119036}
  passage: {shape: cube, y: -0.312, z: 2.4397, size: 2.268}
  mesh: meshes/wall_09.obj
- x: 46.8634
  thickness: 0.3
  appearance: {shade: 0.327, texture_seed: 1955036574}
  passage: {shape: cube, y: -0.352, z: 2.6426, size: 1.6631}
  mesh: meshes/wall_10.obj
