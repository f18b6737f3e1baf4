format_version: 1
name: level_180
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.4469}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0883, texture_seed: 959665244}
  passage: {shape: sphere, y: 0.1339, z: 1.8713, size: 1.5813}
  mesh: meshes/wall_00.obj
