format_version: 1
name: level_023
seed: 5000
corridor: {length: 10.0041, width: 6.0, height: 4.0, shade: 0.5154}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 8.0041
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2614, texture_seed: 1349537036}
  passage: {shape: cube, y: -1.4884, z: 2.1807, size: 1.4452}
  mesh: meshes/wall_00.obj
- x: 7.4541
  thickness: 0.3
  appearance: {shade: 0.8843, texture_seed: 254450684}
  passage: {shape: cube, y: -0.1708, z: 1.7553, size: 2.0134}
  mesh: meshes/wall_01.obj
