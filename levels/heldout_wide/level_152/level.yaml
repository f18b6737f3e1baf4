format_version: 1
name: level_152
seed: 5000
corridor: {length: 30.5566, width: 6.0, height: 4.0, shade: 0.5157}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 28.5566
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6034, texture_seed: 1611988378}
  passage: {shape: cube, y: -0.16, z: 1.5544, size: 1.8451}
  mesh: meshes/wall_00.obj
- x: 7.8519
  thickness: 0.3
  appearance: {shade: 0.2637, texture_seed: 2070709572}
  passage: {shape: cube, y: -0.585, z: 2.5788, size: 2.2022}
  mesh: meshes/wall_01.obj
- x: 13.6643
  thickness: 0.3
  appearance: {shade: 0.6041, texture_seed: 790334890}
  passage: {shape: cube, y: -0.1238, z: 2.0392, size: 1.5044}
  mesh: meshes/wall_02.obj
- x: 17.4229
  thickness: 0.3
  appearance: {shade: 0.1988, texture_seed: 1163649864}
  passage: {shape: cube, y: 1.3536, z: 1.3856, size: 1.6839}
  mesh: meshes/wall_03.obj
- x: 22.2766
  thickness: 0.3
  appearance: {shade: 0.8768, texture_seed: 393382876}
  passage: {shape: sphere, y: 0.9575, z: 1.8976, size: 1.9053}
  mesh: meshes/wall_04.obj
- x: 28.0066
  thickness: 0.3
  appearance: {shade: 0.1103, texture_seed: 1596892384}
  passage: {shape: sphere, y: 1.2348, z: 1.9979, size: 2.0264}
  mesh: meshes/wall_05.obj
