format_version: 1
name: level_017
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
  appearance: {shade: 0.2293, texture_seed: 666694081}
  passage: {shape: cube, y: 0.1843, z: 2.7746, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.719, texture_seed: 884417869}
  passage: {shape: cube, y: 0.6991, z: 2.1813, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1605, texture_seed: 892148845}
  passage: {shape: cube, y: -0.0034, z: 2.5207, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8405, texture_seed: 2063187219}
  passage: {shape: cube, y: 0.005, z: 1.9813, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2933, texture_seed: 341315484}
  passage: {shape: cube, y: 1.1354, z: 2.6521, size: 2.0}
  mesh: meshes/wall_04.obj
