format_version: 1
name: level_145
seed: 5000
corridor: {length: 11.8727, width: 6.0, height: 4.0, shade: 0.5077}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 9.8727
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1488, texture_seed: 723102148}
  passage: {shape: cube, y: -0.142, z: 1.9484, size: 1.7103}
  mesh: meshes/wall_00.obj
- x: 9.3227
  thickness: 0.3
  appearance: {shade: 0.646, texture_seed: 752564409}
  passage: {shape: cube, y: 1.1139, z: 2.2269, size: 1.4515}
  mesh: meshes/wall_01.obj
