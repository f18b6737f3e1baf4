format_version: 1
name: level_096
seed: 5000
corridor: {length: 11.8293, width: 6.0, height: 4.0, shade: 0.5515}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 9.8293
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8147, texture_seed: 1284094348}
  passage: {shape: cube, y: 0.1355, z: 2.7771, size: 1.8731}
  mesh: meshes/wall_00.obj
- x: 9.2793
  thickness: 0.3
  appearance: {shade: 0.1691, texture_seed: 799689819}
  passage: {shape: cube, y: 0.5614, z: 2.4827, size: 1.7801}
  mesh: meshes/wall_01.obj
