format_version: 1
name: level_078
seed: 4000
corridor: {length: 13.861, width: 6.0, height: 4.0, shade: 0.467}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.861
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1981, texture_seed: 1736802483}
  passage: {shape: sphere, y: -1.0727, z: 2.2635, size: 1.6565}
  mesh: meshes/wall_00.obj
- x: 7.3214
  thickness: 0.3
  appearance: {shade: 0.6816, texture_seed: 1902368817}
  passage: {shape: sphere, y: 0.1244, z: 2.303, size: 1.6087}
  mesh: meshes/wall_01.obj
- x: 11.311
  thickness: 0.3
  appearance: {shade: 0.2913, texture_seed: 103344394}
  passage: {shape: cube, y: 0.9128, z: 2.1317, size: 2.2245}
  mesh: meshes/wall_02.obj
