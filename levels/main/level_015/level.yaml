format_version: 1
name: level_015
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
  appearance: {shade: 0.2448, texture_seed: 1436561445}
  passage: {shape: cube, y: 0.0025, z: 2.4567, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7492, texture_seed: 1419343532}
  passage: {shape: cube, y: -0.38, z: 2.152, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2923, texture_seed: 981342336}
  passage: {shape: cube, y: -1.29, z: 1.8924, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6737, texture_seed: 560686706}
  passage: {shape: cube, y: -0.5773, z: 2.11, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.3134, texture_seed: 277773505}
  passage: {shape: cube, y: -0.5626, z: 2.4674, size: 2.0}
  mesh: meshes/wall_04.obj
