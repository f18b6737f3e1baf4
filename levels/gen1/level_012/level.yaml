format_version: 1
name: level_012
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
  appearance: {shade: 0.2878, texture_seed: 1325984965}
  passage: {shape: cube, y: -0.8685, z: 2.5769, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6786, texture_seed: 1624446797}
  passage: {shape: cube, y: 0.1531, z: 2.092, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2331, texture_seed: 869162633}
  passage: {shape: cube, y: -0.5313, z: 2.0739, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7651, texture_seed: 1431641264}
  passage: {shape: cube, y: -0.8871, z: 1.8795, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1505, texture_seed: 1202394170}
  passage: {shape: cube, y: -1.4098, z: 2.4407, size: 2.0}
  mesh: meshes/wall_04.obj
