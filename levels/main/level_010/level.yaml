format_version: 1
name: level_010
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
  appearance: {shade: 0.2535, texture_seed: 457633730}
  passage: {shape: cube, y: 0.4549, z: 2.4772, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7112, texture_seed: 1975469991}
  passage: {shape: cube, y: 0.8051, z: 2.7728, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3088, texture_seed: 81415540}
  passage: {shape: cube, y: 0.7548, z: 2.6671, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6302, texture_seed: 1387533694}
  passage: {shape: cube, y: -0.4263, z: 2.6184, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2005, texture_seed: 1953815290}
  passage: {shape: cube, y: -0.0877, z: 1.9754, size: 2.0}
  mesh: meshes/wall_04.obj
