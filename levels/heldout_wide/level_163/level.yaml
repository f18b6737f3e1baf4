format_version: 1
name: level_163
seed: 5000
corridor: {length: 9.3123, width: 6.0, height: 4.0, shade: 0.4316}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 7.3123
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8625, texture_seed: 1343476688}
  passage: {shape: sphere, y: -1.1931, z: 2.536, size: 2.3436}
  mesh: meshes/wall_00.obj
- x: 6.7623
  thickness: 0.3
  appearance: {shade: 0.1683, texture_seed: 1473774185}
  passage: {shape: cube, y: 0.4278, z: 1.4413, size: 1.9351}
  mesh: meshes/wall_01.obj
