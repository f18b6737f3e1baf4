format_version: 1
name: level_161
seed: 5000
corridor: {length: 15.6159, width: 6.0, height: 4.0, shade: 0.6168}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 13.6159
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3415, texture_seed: 544594168}
  passage: {shape: cube, y: 1.3949, z: 2.3208, size: 1.9035}
  mesh: meshes/wall_00.obj
- x: 8.033
  thickness: 0.3
  appearance: {shade: 0.7812, texture_seed: 57703448}
  passage: {shape: cube, y: -0.7803, z: 2.1945, size: 1.3591}
  mesh: meshes/wall_01.obj
- x: 13.0659
  thickness: 0.3
  appearance: {shade: 0.1914, texture_seed: 2145779915}
  passage: {shape: cube, y: 0.8652, z: 2.4467, size: 1.6017}
  mesh: meshes/wall_02.obj
