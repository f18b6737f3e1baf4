format_version: 1
name: level_198
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.6469}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2554, texture_seed: 1734625928}
  passage: {shape: sphere, y: 0.9244, z: 2.4055, size: 2.3138}
  mesh: meshes/wall_00.obj
