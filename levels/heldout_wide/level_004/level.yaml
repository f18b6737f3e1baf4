format_version: 1
name: level_004
seed: 5000
corridor: {length: 63.2237, width: 6.0, height: 4.0, shade: 0.6605}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 61.2237
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8717, texture_seed: 1175708586}
  passage: {shape: sphere, y: 0.0664, z: 1.3867, size: 1.5618}
  mesh: meshes/wall_00.obj
- x: 7.7982
  thickness: 0.3
  appearance: {shade: 0.1829, texture_seed: 1411591320}
  passage: {shape: cube, y: -0.7948, z: 2.302, size: 1.8102}
  mesh: meshes/wall_01.obj
- x: 13.7276
  thickness: 0.3
  appearance: {shade: 0.7338, texture_seed: 148989567}
  passage: {shape: cube, y: -1.3674, z: 1.8172, size: 2.3436}
  mesh: meshes/wall_02.obj
- x: 17.8727
  thickness: 0.3
  appearance: {shade: 0.1901, texture_seed: 1352209097}
  passage: {shape: sphere, y: 0.1782, z: 2.0833, size: 1.632}
  mesh: meshes/wall_03.obj
- x: 22.7685
  thickness: 0.3
  appearance: {shade: 0.8806, texture_seed: 680022962}
  passage: {shape: sphere, y: -0.7421, z: 1.5192, size: 1.1552}
  mesh: meshes/wall_04.obj
- x: 27.1918
  thickness: 0.3
  appearance: {shade: 0.1184, texture_seed: 420499719}
  passage: {shape: cube, y: -0.9613, z: 1.8725, size: 1.8964}
  mesh: meshes/wall_05.obj
- x: 31.2427
  thickness: 0.3
  appearance: {shade: 0.6199, texture_seed: 1673093508}
  passage: {shape: sphere, y: 0.4681, z: 2.1187, size: 1.6468}
  mesh: meshes/wall_06.obj
- x: 36.4372
  thickness: 0.3
  appearance: {shade: 0.2583, texture_seed: 229883123}
  passage: {shape: cube, y: -0.4665, z: 1.9218, size: 2.3925}
  mesh: meshes/wall_07.obj
- x: 41.2897
  thickness: 0.3
  appearance: {shade: 0.7234, texture_seed: 1466068998}
  passage: {shape: sphere, y: -0.0009, z: 2.3497, size: 1.0761}
  mesh: meshes/wall_08.obj
- x: 44.2909
  thickness: 0.3
  appearance: {shade: 0.142, texture_seed: 979830254}
  passage: {shape: sphere, y: -0.6711, z: 2.3163, size: 1.56}
  mesh: meshes/wall_09.obj
- x: 49.256
  thickness: 0.3
  appearance: {shade: 0.8537, texture_seed: 1676345504}
  passage: {shape: cube, y: 0.7663, z: 2.5673, size: 1.0681}
  mesh: meshes/wall_10.obj
- x: 54.8601
  thickness: 0.3
  appearance: {shade: 0.3478, texture_seed: 198114485}
  passage: {shape: cube, y: 0.0343, z: 2.6365, size: 1.2093}
  mesh: meshes/wall_11.obj
- x: 60.6737
  thickness: 0.3
  appearance: {shade: 0.846, texture_seed: 1705287442}
  passage: {shape: cube, y: 0.5583, z: 1.6282, size: 2.3331}
  mesh: meshes/wall_12.obj
