format_version: 1
name: level_009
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
  appearance: {shade: 0.2402, texture_seed: 548636150}
  passage: {shape: cube, y: 1.4702, z: 2.5479, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6777, texture_seed: 436921167}
  passage: {shape: cube, y: 0.9032, z: 1.8349, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1368, texture_seed: 554179776}
  passage: {shape: cube, y: 1.1263, z: 1.7046, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8132, texture_seed: 1141592844}
  passage: {shape: cube, y: 0.0285, z: 2.4195, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.3053, texture_seed: 1585666696}
  passage: {shape: cube, y: 0.511, z: 2.7359, size: 2.0}
  mesh: meshes/wall_04.obj
