format_version: 1
name: level_018
seed: 4000
corridor: {length: 13.5348, width: 6.0, height: 4.0, shade: 0.4453}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.5348
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6655, texture_seed: 1725791257}
  passage: {shape: sphere, y: -1.1567, z: 2.7657, size: 1.771}
  mesh: meshes/wall_00.obj
- x: 7.6695
  thickness: 0.3
  appearance: {shade: 0.2321, texture_seed: 1316801973}
  passage: {shape: cube, y: -0.0415, z: 2.1275, size: 2.1036}
  mesh: meshes/wall_01.obj
- x: 10.9848
  thickness: 0.3
  appearance: {shade: 0.6843, texture_seed: 1200758646}
  passage: {shape: cube, y: 0.8005, z: 1.6339, size: 1.8087}
  mesh: meshes/wall_02.obj
