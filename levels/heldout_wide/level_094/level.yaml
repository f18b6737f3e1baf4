format_version: 1
name: level_094
seed: 5000
corridor: {length: 36.3396, width: 6.0, height: 4.0, shade: 0.6508}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 34.3396
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2602, texture_seed: 1684463295}
  passage: {shape: cube, y: -0.7027, z: 1.2491, size: 2.0503}
  mesh: meshes/wall_00.obj
- x: 9.0689
  thickness: 0.3
  appearance: {shade: 0.8312, texture_seed: 1102685001}
  passage: {shape: cube, y: 0.191, z: 1.9031, size: 1.3113}
  mesh: meshes/wall_01.obj
- x: 13.3974
  thickness: 0.3
  appearance: {shade: 0.2667, texture_seed: 921396370}
  passage: {shape: sphere, y: -0.9104, z: 2.0145, size: 1.797}
  mesh: meshes/wall_02.obj
- x: 16.685
  thickness: 0.3
  appearance: {shade: 0.8965, texture_seed: 327561067}
  passage: {shape: sphere, y: -0.8877, z: 2.7197, size: 1.5791}
  mesh: meshes/wall_03.obj
- x: 22.677
  thickness: 0.3
  appearance: {shade: 0.1884, texture_seed: 1577602281}
  passage: {shape: cube, y: -1.493, z: 1.7563, size: 1.8036}
  mesh: meshes/wall_04.obj
- x: 28.3174
  thickness: 0.3
  appearance: {shade: 0.7105, texture_seed: 1331670514}
  passage: {shape: cube, y: -1.0216, z: 1.7135, size: 1.9408}
  mesh: meshes/wall_05.obj
- x: 33.7896
  thickness: 0.3
  appearance: {shade: 0.209, texture_seed: 1465209033}
  passage: {shape: sphere, y: 1.4828, z: 1.6916, size: 1.2089}
  mesh: meshes/wall_06.obj
