format_version: 1
name: level_009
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
  appearance: {shade: 0.134, texture_seed: 420064464}
  passage: {shape: cube, y: -0.1081, z: 2.1911, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7983, texture_seed: 1079396790}
  passage: {shape: cube, y: 0.056, z: 1.4862, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2056, texture_seed: 1831049809}
  passage: {shape: cube, y: 0.5863, z: 1.4829, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8375, texture_seed: 43442693}
  passage: {shape: cube, y: -0.191, z: 2.1265, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2267, texture_seed: 949426780}
  passage: {shape: cube, y: 0.7418, z: 1.6516, size: 2.0}
  mesh: meshes/wall_04.obj
