format_version: 1
name: level_194
seed: 5000
corridor: {length: 14.698, width: 6.0, height: 4.0, shade: 0.5276}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.698
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6049, texture_seed: 2131904233}
  passage: {shape: sphere, y: 0.7103, z: 1.4491, size: 2.1912}
  mesh: meshes/wall_00.obj
- x: 7.7014
  thickness: 0.3
  appearance: {shade: 0.3498, texture_seed: 199485530}
  passage: {shape: cube, y: -0.7155, z: 2.0484, size: 2.1162}
  mesh: meshes/wall_01.obj
- x: 12.148
  thickness: 0.3
  appearance: {shade: 0.6096, texture_seed: 1503941060}
  passage: {shape: cube, y: -0.8233, z: 2.0591, size: 1.1842}
  mesh: meshes/wall_02.obj
