format_version: 1
name: level_124
seed: 5000
corridor: {length: 10.0689, width: 6.0, height: 4.0, shade: 0.5242}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 8.0689
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3301, texture_seed: 120246350}
  passage: {shape: cube, y: 0.6183, z: 1.7351, size: 1.957}
  mesh: meshes/wall_00.obj
- x: 7.5189
  thickness: 0.3
  appearance: {shade: 0.6921, texture_seed: 256835614}
  passage: {shape: sphere, y: 1.1123, z: 2.3026, size: 1.6486}
  mesh: meshes/wall_01.obj
