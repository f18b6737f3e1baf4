format_version: 1
name: level_088
seed: 5000
corridor: {length: 37.6223, width: 6.0, height: 4.0, shade: 0.4157}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 35.6223
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8587, texture_seed: 545336307}
  passage: {shape: cube, y: -0.5348, z: 1.3393, size: 1.1156}
  mesh: meshes/wall_00.obj
- x: 7.1285
  thickness: 0.3
  appearance: {shade: 0.3463, texture_seed: 196322760}
  passage: {shape: sphere, y: -0.3725, z: 2.6558, size: 2.0106}
  mesh: meshes/wall_01.obj
- x: 11.6893
  thickness: 0.3
  appearance: {shade: 0.6995, texture_seed: 951727642}
  passage: {shape: cube, y: 0.1142, z: 2.3284, size: 1.2628}
  mesh: meshes/wall_02.obj
- x: 16.9636
  thickness: 0.3
  appearance: {shade: 0.1941, texture_seed: 618948515}
  passage: {shape: cube, y: 0.3706, z: 1.7898, size: 1.2496}
  mesh: meshes/wall_03.obj
- x: 21.9857
  thickness: 0.3
  appearance: {shade: 0.6319, texture_seed: 238335798}
  passage: {shape: cube, y: 1.2051, z: 1.5457, size: 2.1346}
  mesh: meshes/wall_04.obj
- x: 25.7456
  thickness: 0.3
  appearance: {shade: 0.2323, texture_seed: 1274766693}
  passage: {shape: sphere, y: -0.7407, z: 1.2559, size: 1.6755}
  mesh: meshes/wall_05.obj
- x: 29.5778
  thickness: 0.3
  appearance: {shade: 0.7997, texture_seed: 1706009300}
  passage: {shape: cube, y: -1.4393, z: 2.5863, size: 1.7035}
  mesh: meshes/wall_06.obj
- x: 35.0723
  thickness: 0.3
  appearance: {shade: 0.0957, texture_seed: 1786752703}
  passage: {shape: sphere, y: -0.5956, z: 1.8936, size: 2.1011}
  mesh: meshes/wall_07.obj
