format_version: 1
name: level_013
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
  appearance: {shade: 0.2115, texture_seed: 2109734065}
  passage: {shape: cube, y: 1.0105, z: 2.2972, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8246, texture_seed: 182991041}
  passage: {shape: cube, y: 1.3627, z: 2.026, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1452, texture_seed: 980251713}
  passage: {shape: cube, y: 0.3288, z: 2.6203, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8147, texture_seed: 932582076}
  passage: {shape: cube, y: 0.7057, z: 2.0595, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2209, texture_seed: 1975668937}
  passage: {shape: cube, y: 0.8746, z: 1.7133, size: 2.0}
  mesh: meshes/wall_04.obj
