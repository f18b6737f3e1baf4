format_version: 1
name: level_060
seed: 5000
corridor: {length: 21.675, width: 6.0, height: 4.0, shade: 0.4831}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.675
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2004, texture_seed: 1950007579}
  passage: {shape: sphere, y: -0.8769, z: 2.1721, size: 1.2614}
  mesh: meshes/wall_00.obj
- x: 7.8089
  thickness: 0.3
  appearance: {shade: 0.8231, texture_seed: 1194600695}
  passage: {shape: sphere, y: 1.0703, z: 1.7256, size: 1.8224}
  mesh: meshes/wall_01.obj
- x: 11.3664
  thickness: 0.3
  appearance: {shade: 0.3589, texture_seed: 1705006498}
  passage: {shape: cube, y: 1.0217, z: 2.1985, size: 1.7832}
  mesh: meshes/wall_02.obj
- x: 15.7067
  thickness: 0.3
  appearance: {shade: 0.728, texture_seed: 1718035033}
  passage: {shape: cube, y: 0.1467, z: 2.4786, size: 2.2194}
  mesh: meshes/wall_03.obj
- x: 19.125
  thickness: 0.3
  appearance: {shade: 0.1493, texture_seed: 1939198534}
  passage: {shape: sphere, y: 0.4354, z: 2.3939, size: 2.2859}
  mesh: meshes/wall_04.obj
