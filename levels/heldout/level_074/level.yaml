format_version: 1
name: level_074
seed: 4000
corridor: {length: 32.0953, width: 6.0, height: 4.0, shade: 0.5523}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.0953
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3181, texture_seed: 272354725}
  passage: {shape: sphere, y: 0.4935, z: 1.4557, size: 2.0727}
  mesh: meshes/wall_00.obj
- x: 8.5512
  thickness: 0.3
  appearance: {shade: 0.8938, texture_seed: 878916710}
  passage: {shape: sphere, y: 1.4873, z: 1.9732, size: 2.2112}
  mesh: meshes/wall_01.obj
- x: 12.1527
  thickness: 0.3
  appearance: {shade: 0.2861, texture_seed: 2062791029}
  passage: {shape: cube, y: 1.3531, z: 1.4568, size: 2.2173}
  mesh: meshes/wall_02.obj
- x: 15.95
  thickness: 0.3
  appearance: {shade: 0.8054, texture_seed: 51442063}
  passage: {shape: cube, y: 1.448, z: 1.9461, size: 2.0602}
  mesh: meshes/wall_03.obj
- x: 20.8567
  thickness: 0.3
  appearance: {shade: 0.2017, texture_seed: 1939351140}
  passage: {shape: sphere, y: 1.0516, z: 1.4789, size: 2.352}
  mesh: meshes/wall_04.obj
- x: 25.833
  thickness: 0.3
  appearance: {shade: 0.8007, texture_seed: 2006264039}
  passage: {shape: cube, y: 1.0533, z: 1.997, size: 2.0353}
  mesh: meshes/wall_05.obj
- x: 29.5453
  thickness: 0.3
  appearance: {shade: 0.3566, texture_seed: 1226356302}
  passage: {shape: sphere, y: 0.3444, z: 1.7241, size: 1.8395}
  mesh: meshes/wall_06.obj
