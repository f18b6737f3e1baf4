format_version: 1
name: level_136
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.4503}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8106, texture_seed: 1674694910}
  passage: {shape: sphere, y: 0.8504, z: 2.3048, size: 2.0358}
  mesh: meshes/wall_00.obj
