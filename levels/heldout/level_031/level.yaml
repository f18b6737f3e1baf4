format_version: 1
name: level_031
seed: 4000
corridor: {length: 17.5758, width: 6.0, height: 4.0, shade: 0.428}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.5758
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1873, texture_seed: 1380707322}
  passage: {shape: sphere, y: -0.8156, z: 2.4586, size: 2.0236}
  mesh: meshes/wall_00.obj
- x: 6.7033
  thickness: 0.3
  appearance: {shade: 0.6623, texture_seed: 1668121789}
  passage: {shape: cube, y: 0.0354, z: 1.9656, size: 1.8664}
  mesh: meshes/wall_01.obj
- x: 10.1275
  thickness: 0.3
  appearance: {shade: 0.1173, texture_seed: 694452293}
  passage: {shape: cube, y: -0.5003, z: 2.4726, size: 2.3074}
  mesh: meshes/wall_02.obj
- x: 15.0258
  thickness: 0.3
  appearance: {shade: 0.8593, texture_seed: 893333259}
  passage: {shape: sphere, y: -0.3107, z: 2.4594, size: 1.6085}
  mesh: meshes/wall_03.obj
