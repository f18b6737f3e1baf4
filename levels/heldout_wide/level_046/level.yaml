format_version: 1
name: level_046
seed: 5000
corridor: {length: 39.2976, width: 6.0, height: 4.0, shade: 0.4143}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 37.2976
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0823, texture_seed: 1676223530}
  passage: {shape: cube, y: 0.5163, z: 2.7708, size: 1.8127}
  mesh: meshes/wall_00.obj
- x: 9.376
  thickness: 0.3
  appearance: {shade: 0.7781, texture_seed: 1601957152}
  passage: {shape: cube, y: -0.8268, z: 1.3299, size: 1.3708}
  mesh: meshes/wall_01.obj
- x: 12.6767
  thickness: 0.3
  appearance: {shade: 0.1845, texture_seed: 1266146841}
  passage: {shape: cube, y: 0.0314, z: 1.264, size: 1.1816}
  mesh: meshes/wall_02.obj
- x: 18.4349
  thickness: 0.3
  appearance: {shade: 0.7334, texture_seed: 1712106134}
  passage: {shape: sphere, y: 1.2006, z: 1.7993, size: 1.5255}
  mesh: meshes/wall_03.obj
- x: 24.1661
  thickness: 0.3
  appearance: {shade: 0.3191, texture_seed: 2078233365}
  passage: {shape: sphere, y: -1.1327, z: 2.0781, size: 1.0922}
  mesh: meshes/wall_04.obj
- x: 27.7355
  thickness: 0.3
  appearance: {shade: 0.8536, texture_seed: 1449015192}
  passage: {shape: cube, y: -0.5619, z: 1.9854, size: 1.3594}
  mesh: meshes/wall_05.obj
- x: 32.5542
  thickness: 0.3
  appearance: {shade: 0.1014, texture_seed: 1396818278}
  passage: {shape: sphere, y: -0.9589, z: 2.5899, size: 1.2756}
  mesh: meshes/wall_06.obj
- x: 36.7476
  thickness: 0.3
  appearance: {shade: 0.8669, texture_seed: 988880637}
  passage: {shape: sphere, y: -0.7668, z: 2.0848, size: 1.1719}
  mesh: meshes/wall_07.obj
