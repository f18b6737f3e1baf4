format_version: 1
name: level_082
seed: 4000
corridor: {length: 15.7067, width: 6.0, height: 4.0, shade: 0.5543}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 13.7067
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8407, texture_seed: 1414518634}
  passage: {shape: sphere, y: -0.4157, z: 2.2983, size: 2.2403}
  mesh: meshes/wall_00.obj
- x: 8.4793
  thickness: 0.3
  appearance: {shade: 0.1263, texture_seed: 2049255327}
  passage: {shape: sphere, y: -1.3358, z: 2.552, size: 1.988}
  mesh: meshes/wall_01.obj
- x: 13.1567
  thickness: 0.3
  appearance: {shade: 0.5905, texture_seed: 1937345540}
  passage: {shape: cube, y: -1.4206, z: 1.7662, size: 1.8339}
  mesh: meshes/wall_02.obj
