format_version: 1
name: level_003
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1674, texture_seed: 1870701798}
  passage: {shape: cube, y: -1.2316, z: 1.2898, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7574, texture_seed: 1880676269}
  passage: {shape: cube, y: -1.1177, z: 1.5578, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1348, texture_seed: 2023343745}
  passage: {shape: cube, y: -0.7914, z: 1.7169, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8496, texture_seed: 1653222513}
  passage: {shape: cube, y: 0.2783, z: 2.2049, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1475, texture_seed: 436045324}
  passage: {shape: cube, y: 0.0689, z: 2.5128, size: 2.0}
  mesh: meshes/wall_04.obj
