format_version: 1
name: level_007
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
  appearance: {shade: 0.2759, texture_seed: 1103231077}
  passage: {shape: cube, y: 1.1, z: 2.7262, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7857, texture_seed: 1914058583}
  passage: {shape: cube, y: 1.2803, z: 2.3052, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2021, texture_seed: 77727679}
  passage: {shape: cube, y: 1.2596, z: 2.6954, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6552, texture_seed: 166489379}
  passage: {shape: cube, y: 1.0263, z: 2.7495, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1398, texture_seed: 1047000698}
  passage: {shape: cube, y: 0.3153, z: 2.6069, size: 2.0}
  mesh: meshes/wall_04.obj
