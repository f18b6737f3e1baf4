format_version: 1
name: level_082
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.6249}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.204, texture_seed: 86704115}
  passage: {shape: sphere, y: 1.1641, z: 2.544, size: 1.7434}
  mesh: meshes/wall_00.obj
