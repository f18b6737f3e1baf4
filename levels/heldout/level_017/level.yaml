format_version: 1
name: level_017
seed: 4000
corridor: {length: 33.037, width: 6.0, height: 4.0, shade: 0.6714}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.037
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2489, texture_seed: 201840923}
  passage: {shape: sphere, y: 1.3284, z: 2.5598, size: 2.1276}
  mesh: meshes/wall_00.obj
- x: 7.6673
  thickness: 0.3
  appearance: {shade: 0.8576, texture_seed: 1012677444}
  passage: {shape: cube, y: 1.46, z: 2.5664, size: 1.9895}
  mesh: meshes/wall_01.obj
- x: 12.0989
  thickness: 0.3
  appearance: {shade: 0.0807, texture_seed: 1215113730}
  passage: {shape: sphere, y: 0.9742, z: 2.1673, size: 2.1205}
  mesh: meshes/wall_02.obj
- x: 15.1163
  thickness: 0.3
  appearance: {shade: 0.66, texture_seed: 1421763424}
  passage: {shape: cube, y: 0.4816, z: 1.6419, size: 1.6532}
  mesh: meshes/wall_03.obj
- x: 19.5987
  thickness: 0.3
  appearance: {shade: 0.2005, texture_seed: 636491898}
  passage: {shape: sphere, y: 0.4906, z: 1.2844, size: 2.1}
  mesh: meshes/wall_04.obj
- x: 23.4512
  thickness: 0.3
  appearance: {shade: 0.5999, texture_seed: 675734645}
  passage: {shape: cube, y: 0.4074, z: 1.2856, size: 2.0506}
  mesh: meshes/wall_05.obj
- x: 26.8197
  thickness: 0.3
  appearance: {shade: 0.3288, texture_seed: 1533599907}
  passage: {shape: cube, y: 1.4032, z: 1.8377, size: 2.0668}
  mesh: meshes/wall_06.obj
- x: 30.487
  thickness: 0.3
  appearance: {shade: 0.8506, texture_seed: 1491473173}
  passage: {shape: sphere, y: 0.6494, z: 1.244, size: 1.8574}
  mesh: meshes/wall_07.obj
