format_version: 1
name: level_005
seed: 5000
corridor: {length: 55.3841, width: 6.0, height: 4.0, shade: 0.4216}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 53.3841
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2144, texture_seed: 507566306}
  passage: {shape: cube, y: 0.8673, z: 2.1585, size: 2.1551}
  mesh: meshes/wall_00.obj
- x: 6.8992
  thickness: 0.3
  appearance: {shade: 0.8327, texture_seed: 214041168}
  passage: {shape: sphere, y: -0.6715, z: 1.3064, size: 1.2405}
  mesh: meshes/wall_01.obj
- x: 10.9763
  thickness: 0.3
  appearance: {shade: 0.2309, texture_seed: 1109604775}
  passage: {shape: cube, y: 1.2834, z: 1.9747, size: 2.0974}
  mesh: meshes/wall_02.obj
- x: 16.3204
  thickness: 0.3
  appearance: {shade: 0.7336, texture_seed: 898966451}
  passage: {shape: cube, y: 0.5465, z: 1.3874, size: 1.9776}
  mesh: meshes/wall_03.obj
- x: 22.1607
  thickness: 0.3
  appearance: {shade: 0.2774, texture_seed: 1984306015}
  passage: {shape: sphere, y: -0.9922, z: 1.9169, size: 1.0525}
  mesh: meshes/wall_04.obj
- x: 25.8553
  thickness: 0.3
  appearance: {shade: 0.8317, texture_seed: 1069158251}
  passage: {shape: sphere, y: -0.9493, z: 2.6306, size: 2.0698}
  mesh: meshes/wall_05.obj
- x: 30.3173
  thickness: 0.3
  appearance: {shade: 0.1354, texture_seed: 210147686}
  passage: {shape: sphere, y: 0.59, z: 2.486, size: 2.2385}
  mesh: meshes/wall_06.obj
- x: 35.8848
  thickness: 0.3
  appearance: {shade: 0.8483, texture_seed: 1849061466}
  passage: {shape: cube, y: 1.2771, z: 1.3498, size: 1.9983}
  mesh: meshes/wall_07.obj
- x: 39.8712
  thickness: 0.3
  appearance: {shade: 0.3566, texture_seed: 333890375}
  passage: {shape: sphere, y: -0.7973, z: 2.5691, size: 1.7596}
  mesh: meshes/wall_08.obj
- x: 44.1408
  thickness: 0.3
  appearance: {shade: 0.8282, texture_seed: 363667527}
  passage: {shape: cube, y: -0.0736, z: 2.3405, size: 1.3657}
  mesh: meshes/wall_09.obj
- x: 48.5487
  thickness: 0.3
  appearance: {shade: 0.3125, texture_seed: 850257963}
  passage: {shape: cube, y: 0.2623, z: 1.5004, size: 2.1127}
  mesh: meshes/wall_10.obj
- x: 52.8341
  thickness: 0.3
  appearance: {shade: 0.6217, texture_seed: 1631263204}
  passage: {shape: cube, y: -0.7955, z: 1.4972, size: 2.2015}
  mesh: meshes/wall_11.obj
