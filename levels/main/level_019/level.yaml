format_version: 1
name: level_019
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
  appearance: {shade: 0.2736, texture_seed: 907402226}
  passage: {shape: cube, y: -0.3557, z: 2.2907, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6704, texture_seed: 1550554604}
  passage: {shape: cube, y: -0.0009, z: 1.5518, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2406, texture_seed: 2106593256}
  passage: {shape: cube, y: -0.2953, z: 2.312, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.672, texture_seed: 1250496630}
  passage: {shape: cube, y: -1.3953, z: 1.9122, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1733, texture_seed: 2084277344}
  passage: {shape: cube, y: -0.3716, z: 1.6206, size: 2.0}
  mesh: meshes/wall_04.obj
