format_version: 1
name: level_098
seed: 4000
corridor: {length: 14.6769, width: 6.0, height: 4.0, shade: 0.655}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.6769
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5964, texture_seed: 1179027757}
  passage: {shape: cube, y: 0.7515, z: 2.2251, size: 1.9407}
  mesh: meshes/wall_00.obj
- x: 8.2088
  thickness: 0.3
  appearance: {shade: 0.1459, texture_seed: 1814861590}
  passage: {shape: cube, y: -0.3586, z: 1.5871, size: 2.1579}
  mesh: meshes/wall_01.obj
- x: 12.1269
  thickness: 0.3
  appearance: {shade: 0.7921, texture_seed: 1982549630}
  passage: {shape: sphere, y: -0.2407, z: 1.992, size: 2.0254}
  mesh: meshes/wall_02.obj
