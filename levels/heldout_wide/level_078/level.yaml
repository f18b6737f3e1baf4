format_version: 1
name: level_078
seed: 5000
corridor: {length: 24.4935, width: 6.0, height: 4.0, shade: 0.4015}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 22.4935
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2275, texture_seed: 380407720}
  passage: {shape: sphere, y: 1.3972, z: 2.5963, size: 1.8827}
  mesh: meshes/wall_00.obj
- x: 9.5629
  thickness: 0.3
  appearance: {shade: 0.7881, texture_seed: 1850842567}
  passage: {shape: sphere, y: 0.1423, z: 1.5066, size: 1.7119}
  mesh: meshes/wall_01.obj
- x: 13.1226
  thickness: 0.3
  appearance: {shade: 0.1232, texture_seed: 904576404}
  passage: {shape: sphere, y: 1.2048, z: 1.3978, size: 2.2133}
  mesh: meshes/wall_02.obj
- x: 17.2763
  thickness: 0.3
  appearance: {shade: 0.8906, texture_seed: 480109191}
  passage: {shape: cube, y: -0.8562, z: 1.9724, size: 2.0246}
  mesh: meshes/wall_03.obj
- x: 21.9435
  thickness: 0.3
  appearance: {shade: 0.2538, texture_seed: 625538751}
  passage: {shape: sphere, y: 0.13, z: 1.3386, size: 1.6432}
  mesh: meshes/wall_04.obj
