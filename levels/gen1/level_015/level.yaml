format_version: 1
name: level_015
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
  appearance: {shade: 0.2054, texture_seed: 1783329607}
  passage: {shape: cube, y: -0.1335, z: 1.2161, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7667, texture_seed: 1016191891}
  passage: {shape: cube, y: -0.2488, z: 1.3071, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.281, texture_seed: 1710002116}
  passage: {shape: cube, y: -1.2586, z: 1.6202, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7473, texture_seed: 1502140270}
  passage: {shape: cube, y: -0.6704, z: 1.309, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2672, texture_seed: 1821530249}
  passage: {shape: cube, y: -0.7234, z: 2.0005, size: 2.0}
  mesh: meshes/wall_04.obj
