format_version: 1
name: level_003
seed: 5000
corridor: {length: 13.6628, width: 6.0, height: 4.0, shade: 0.4652}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.6628
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1145, texture_seed: 1368031314}
  passage: {shape: sphere, y: -1.2348, z: 2.1076, size: 1.2259}
  mesh: meshes/wall_00.obj
- x: 7.8058
  thickness: 0.3
  appearance: {shade: 0.6397, texture_seed: 805459912}
  passage: {shape: cube, y: -0.0415, z: 2.2766, size: 2.2859}
  mesh: meshes/wall_01.obj
- x: 11.1128
  thickness: 0.3
  appearance: {shade: 0.3105, texture_seed: 424263509}
  passage: {shape: cube, y: -0.1484, z: 2.6275, size: 1.9193}
  mesh: meshes/wall_02.obj
