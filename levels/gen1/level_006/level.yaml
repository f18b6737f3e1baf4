format_version: 1
name: level_006
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2998, texture_seed: 177053527}
  passage: {shape: cube, y: -0.1216, z: 2.4009, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.729, texture_seed: 216416554}
  passage: {shape: cube, y: -0.469, z: 2.4103, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1568, texture_seed: 97233631}
  passage: {shape: cube, y: 0.1835, z: 1.6785, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8413, texture_seed: 1070384190}
  passage: {shape: cube, y: 0.5887, z: 2.1842, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1879, texture_seed: 728131448}
  passage: {shape: cube, y: -0.0692, z: 1.8695, size: 2.0}
  mesh: meshes/wall_04.obj
