format_version: 1
name: level_051
seed: 5000
corridor: {length: 6.15, width: 6.0, height: 4.0, shade: 0.6874}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 4.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2906, texture_seed: 1937565056}
  passage: {shape: sphere, y: -0.8535, z: 2.4597, size: 2.1804}
  mesh: meshes/wall_00.obj
