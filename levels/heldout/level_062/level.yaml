format_version: 1
name: level_062
seed: 4000
corridor: {length: 35.5173, width: 6.0, height: 4.0, shade: 0.4254}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.5173
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3372, texture_seed: 1606069294}
  passage: {shape: sphere, y: -0.1819, z: 1.2988, size: 1.8181}
  mesh: meshes/wall_00.obj
- x: 8.2311
  thickness: 0.3
  appearance: {shade: 0.6849, texture_seed: 941709487}
  passage: {shape: cube, y: -0.8239, z: 1.619, size: 2.2385}
  mesh: meshes/wall_01.obj
- x: 12.2319
  thickness: 0.3
  appearance: {shade: 0.1405, texture_seed: 54374641}
  passage: {shape: cube, y: -0.6592, z: 1.7932, size: 2.1881}
  mesh: meshes/wall_02.obj
- x: 16.9734
  thickness: 0.3
  appearance: {shade: 0.752, texture_seed: 1460834543}
  passage: {shape: sphere, y: -0.6353, z: 1.8105, size: 1.7121}
  mesh: meshes/wall_03.obj
- x: 21.315
  thickness: 0.3
  appearance: {shade: 0.1318, texture_seed: 1265516142}
  passage: {shape: sphere, y: -0.6538, z: 2.3055, size: 2.1735}
  mesh: meshes/wall_04.obj
- x: 25.4742
  thickness: 0.3
  appearance: {shade: 0.8212, texture_seed: 278843550}
  passage: {shape: cube, y: -0.843, z: 2.1443, size: 2.1213}
  mesh: meshes/wall_05.obj
- x: 29.4544
  thickness: 0.3
  appearance: {shade: 0.1728, texture_seed: 58515958}
  passage: {shape: sphere, y: -0.6823, z: 1.7508, size: 2.1183}
  mesh: meshes/wall_06.obj
- x: 32.9673
  thickness: 0.3
  appearance: {shade: 0.6881, texture_seed: 1282232686}
  passage: {shape: cube, y: -0.612, z: 2.15, size: 2.0817}
  mesh: meshes/wall_07.obj
