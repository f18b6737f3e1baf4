format_version: 1
name: level_018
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
  appearance: {shade: 0.2091, texture_seed: 1848266192}
  passage: {shape: cube, y: -1.2396, z: 1.7458, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6483, texture_seed: 1505087443}
  passage: {shape: cube, y: -0.2813, z: 1.817, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2644, texture_seed: 471030323}
  passage: {shape: cube, y: 0.2245, z: 1.9916, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7693, texture_seed: 452357287}
  passage: {shape: cube, y: -0.308, z: 2.7005, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1588, texture_seed: 473083385}
  passage: {shape: cube, y: -0.8321, z: 2.7676, size: 2.0}
  mesh: meshes/wall_04.obj
