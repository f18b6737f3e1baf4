format_version: 1
name: level_169
seed: 5000
corridor: {length: 65.3925, width: 6.0, height: 4.0, shade: 0.5294}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.3925
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7693, texture_seed: 794869873}
  passage: {shape: sphere, y: -0.8595, z: 2.4201, size: 2.2513}
  mesh: meshes/wall_00.obj
- x: 9.255
  thickness: 0.3
  appearance: {shade: 0.3417, texture_seed: 683041872}
  passage: {shape: sphere, y: -1.1608, z: 2.3742, size: 2.1236}
  mesh: meshes/wall_01.obj
- x: 12.3566
  thickness: 0.3
  appearance: {shade: 0.824, texture_seed: 1990353407}
  passage: {shape: sphere, y: -0.3189, z: 2.6051, size: 1.9882}
  mesh: meshes/wall_02.obj
- x: 17.5522
  thickness: 0.3
  appearance: {shade: 0.1528, texture_seed: 1880074336}
  passage: {shape: cube, y: 0.9648, z: 1.4519, size: 1.9174}
  mesh: meshes/wall_03.obj
- x: 23.0396
  thickness: 0.3
  appearance: {shade: 0.8338, texture_seed: 1660681154}
  passage: {shape: cube, y: -1.1997, z: 1.9042, size: 1.0544}
  mesh: meshes/wall_04.obj
- x: 27.8336
  thickness: 0.3
  appearance: {shade: 0.155, texture_seed: 1699022917}
  passage: {shape: sphere, y: -0.5722, z: 2.5177, size: 2.3612}
  mesh: meshes/wall_05.obj
- x: 32.7764
  thickness: 0.3
  appearance: {shade: 0.7877, texture_seed: 1892494907}
  passage: {shape: sphere, y: 0.0363, z: 2.0395, size: 2.1361}
  mesh: meshes/wall_06.obj
- x: 36.4325
  thickness: 0.3
  appearance: {shade: 0.115, texture_seed: 1784081412}
  passage: {shape: sphere, y: -1.2379, z: 2.0801, size: 1.747}
  mesh: meshes/wall_07.obj
- x: 41.5568
  thickness: 0.3
  appearance: {shade: 0.7777, texture_seed: 407072410}
  passage: {shape: cube, y: -0.1196, z: 2.4719, size: 1.3775}
  mesh: meshes/wall_08.obj
- x: 44.5996
  thickness: 0.3
  appearance: {shade: 0.3158, texture_seed: 1051440803}
  passage: {shape: cube, y: 0.2696, z: 1.9646, size: 1.9083}
  mesh: meshes/wall_09.obj
- x: 49.831
  thickness: 0.3
  appearance: {shade: 0.7001, texture_seed: 2017556697}
  passage: {shape: cube, y: 0.5271, z: 2.1823, size: 1.8275}
  mesh: meshes/wall_10.obj
- x: 55.1543
  thickness: 0.3
  appearance: {shade: 0.2785, texture_seed: 1926867232}
  passage: {shape: cube, y: 0.3196, z: 1.8231, size: 2.3194}
  mesh: meshes/wall_11.obj
- x: 59.5533
  thickness: 0.3
  appearance: {shade: 0.6881, texture_seed: 1607596976}
  passage: {shape: sphere, y: 0.0968, z: 2.4673, size: 1.1733}
  mesh: meshes/wall_12.obj
- x: 62.8425
  thickness: 0.3
  appearance: {shade: 0.1917, texture_seed: 1234511118}
  passage: {shape: sphere, y: -0.1574, z: 1.8348, size: 1.4686}
  mesh: meshes/wall_13.obj
