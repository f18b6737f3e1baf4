format_version: 1
name: level_017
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
  appearance: {shade: 0.2879, texture_seed: 1447537385}
  passage: {shape: cube, y: -0.6597, z: 2.5508, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7728, texture_seed: 995980941}
  passage: {shape: cube, y: -1.1071, z: 2.0669, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1755, texture_seed: 327105438}
  passage: {shape: cube, y: -0.3695, z: 1.3326, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7891, texture_seed: 1732054533}
  passage: {shape: cube, y: 0.6686, z: 1.9916, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2256, texture_seed: 705131539}
  passage: {shape: cube, y: 0.9206, z: 2.6794, size: 2.0}
  mesh: meshes/wall_04.obj
