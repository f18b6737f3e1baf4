format_version: 1
name: level_042
seed: 4000
corridor: {length: 27.4086, width: 6.0, height: 4.0, shade: 0.5842}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 25.4086
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3573, texture_seed: 789647551}
  passage: {shape: sphere, y: 0.2484, z: 2.5546, size: 2.3577}
  mesh: meshes/wall_00.obj
- x: 6.9472
  thickness: 0.3
  appearance: {shade: 0.5803, texture_seed: 181247728}
  passage: {shape: cube, y: 1.1102, z: 1.7584, size: 2.3233}
  mesh: meshes/wall_01.obj
- x: 11.3861
  thickness: 0.3
  appearance: {shade: 0.0885, texture_seed: 1782497983}
  passage: {shape: sphere, y: 0.3606, z: 1.4631, size: 1.9361}
  mesh: meshes/wall_02.obj
- x: 16.3354
  thickness: 0.3
  appearance: {shade: 0.5919, texture_seed: 23794801}
  passage: {shape: sphere, y: 1.4269, z: 1.6946, size: 1.8949}
  mesh: meshes/wall_03.obj
- x: 20.7055
  thickness: 0.3
  appearance: {shade: 0.146, texture_seed: 1586350716}
  passage: {shape: cube, y: 1.0853, z: 1.7813, size: 1.825}
  mesh: meshes/wall_04.obj
- x: 24.8586
  thickness: 0.3
  appearance: {shade: 0.6174, texture_seed: 887734750}
  passage: {shape: sphere, y: 0.8478, z: 1.3136, size: 1.8941}
  mesh: meshes/wall_05.obj
