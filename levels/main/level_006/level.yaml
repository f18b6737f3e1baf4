format_version: 1
name: level_006
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1531, texture_seed: 1668112928}
  passage: {shape: cube, y: 0.8002, z: 1.7628, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7731, texture_seed: 1284497971}
  passage: {shape: cube, y: 0.5002, z: 2.5213, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1703, texture_seed: 897910501}
  passage: {shape: cube, y: 0.7561, z: 2.2278, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7384, texture_seed: 567740989}
  passage: {shape: cube, y: 0.4386, z: 1.6749, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.277, texture_seed: 1857731006}
  passage: {shape: cube, y: -0.6042, z: 1.8259, size: 2.0}
  mesh: meshes/wall_04.obj
