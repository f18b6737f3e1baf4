format_version: 1
name: level_032
seed: 5000
corridor: {length: 20.6024, width: 6.0, height: 4.0, shade: 0.4583}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.6024
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7179, texture_seed: 1343315268}
  passage: {shape: sphere, y: -0.9688, z: 1.3933, size: 1.2681}
  mesh: meshes/wall_00.obj
- x: 9.4399
  thickness: 0.3
  appearance: {shade: 0.3423, texture_seed: 260530943}
  passage: {shape: sphere, y: 1.2234, z: 1.2088, size: 1.5393}
  mesh: meshes/wall_01.obj
- x: 13.2947
  thickness: 0.3
  appearance: {shade: 0.7585, texture_seed: 1617966846}
  passage: {shape: cube, y: 1.1851, z: 1.5208, size: 1.9089}
  mesh: meshes/wall_02.obj
- x: 18.0524
  thickness: 0.3
  appearance: {shade: 0.2143, texture_seed: 1035631520}
  passage: {shape: cube, y: -1.2995, z: 2.5761, size: 2.2079}
  mesh: meshes/wall_03.obj
