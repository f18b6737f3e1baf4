format_version: 1
name: level_099
seed: 5000
corridor: {length: 35.9687, width: 6.0, height: 4.0, shade: 0.4252}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.9687
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.126, texture_seed: 1301157401}
  passage: {shape: sphere, y: 0.0955, z: 2.7284, size: 1.9167}
  mesh: meshes/wall_00.obj
- x: 9.0564
  thickness: 0.3
  appearance: {shade: 0.8744, texture_seed: 1985686096}
  passage: {shape: sphere, y: -1.2621, z: 2.2686, size: 1.9528}
  mesh: meshes/wall_01.obj
- x: 12.7726
  thickness: 0.3
  appearance: {shade: 0.1374, texture_seed: 1190991332}
  passage: {shape: cube, y: 1.4698, z: 1.7338, size: 2.3564}
  mesh: meshes/wall_02.obj
- x: 17.1798
  thickness: 0.3
  appearance: {shade: 0.72, texture_seed: 1155845255}
  passage: {shape: cube, y: 0.5976, z: 2.5339, size: 1.0843}
  mesh: meshes/wall_03.obj
- x: 22.9927
  thickness: 0.3
  appearance: {shade: 0.223, texture_seed: 2102087441}
  passage: {shape: sphere, y: 1.4607, z: 2.359, size: 2.318}
  mesh: meshes/wall_04.obj
- x: 27.4402
  thickness: 0.3
  appearance: {shade: 0.7057, texture_seed: 1331553083}
  passage: {shape: sphere, y: 1.1625, z: 1.4454, size: 1.7787}
  mesh: meshes/wall_05.obj
- x: 33.4187
  thickness: 0.3
  appearance: {shade: 0.1701, texture_seed: 779984871}
  passage: {shape: sphere, y: 1.1006, z: 2.2771, size: 2.2332}
  mesh: meshes/wall_06.obj
