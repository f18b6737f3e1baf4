format_version: 1
name: level_008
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
  appearance: {shade: 0.3192, texture_seed: 664110152}
  passage: {shape: cube, y: 1.1212, z: 1.4208, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7793, texture_seed: 68725393}
  passage: {shape: cube, y: 0.4557, z: 2.0926, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3088, texture_seed: 2047313632}
  passage: {shape: cube, y: 1.4503, z: 1.6269, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6596, texture_seed: 1567266628}
  passage: {shape: cube, y: 0.6292, z: 2.1408, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2015, texture_seed: 641782645}
  passage: {shape: cube, y: -0.5174, z: 2.6564, size: 2.0}
  mesh: meshes/wall_04.obj
