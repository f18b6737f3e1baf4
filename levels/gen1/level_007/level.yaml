format_version: 1
name: level_007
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
  appearance: {shade: 0.171, texture_seed: 1549539443}
  passage: {shape: cube, y: -0.6084, z: 2.6191, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6422, texture_seed: 479168809}
  passage: {shape: cube, y: -0.8072, z: 2.1923, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1815, texture_seed: 153366021}
  passage: {shape: cube, y: -0.4184, z: 2.4879, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7801, texture_seed: 208288481}
  passage: {shape: cube, y: -0.9243, z: 1.936, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2198, texture_seed: 1104792860}
  passage: {shape: cube, y: -0.1127, z: 2.6509, size: 2.0}
  mesh: meshes/wall_04.obj
