format_version: 1
name: level_020
seed: 4000
corridor: {length: 21.756, width: 6.0, height: 4.0, shade: 0.6348}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.756
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6725, texture_seed: 185395552}
  passage: {shape: cube, y: -0.649, z: 1.4388, size: 2.3996}
  mesh: meshes/wall_00.obj
- x: 6.8375
  thickness: 0.3
  appearance: {shade: 0.1161, texture_seed: 247055740}
  passage: {shape: cube, y: -0.9649, z: 2.1206, size: 1.6499}
  mesh: meshes/wall_01.obj
- x: 9.995
  thickness: 0.3
  appearance: {shade: 0.6391, texture_seed: 277648542}
  passage: {shape: sphere, y: -1.3634, z: 1.9254, size: 1.7682}
  mesh: meshes/wall_02.obj
- x: 14.4445
  thickness: 0.3
  appearance: {shade: 0.1133, texture_seed: 649056288}
  passage: {shape: cube, y: -0.4805, z: 2.3662, size: 2.1028}
  mesh: meshes/wall_03.obj
- x: 19.206
  thickness: 0.3
  appearance: {shade: 0.8486, texture_seed: 134794396}
  passage: {shape: cube, y: -0.7545, z: 2.2219, size: 1.9491}
  mesh: meshes/wall_04.obj
