format_version: 1
name: level_157
seed: 5000
corridor: {length: 14.3587, width: 6.0, height: 4.0, shade: 0.6445}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.3587
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1786, texture_seed: 577640268}
  passage: {shape: cube, y: -0.7295, z: 1.7282, size: 2.3257}
  mesh: meshes/wall_00.obj
- x: 7.2783
  thickness: 0.3
  appearance: {shade: 0.8758, texture_seed: 451839786}
  passage: {shape: cube, y: -0.8863, z: 2.0335, size: 1.7791}
  mesh: meshes/wall_01.obj
- x: 11.8087
  thickness: 0.3
  appearance: {shade: 0.2592, texture_seed: 1330173807}
  passage: {shape: cube, y: -1.0416, z: 1.5871, size: 1.9671}
  mesh: meshes/wall_02.obj
