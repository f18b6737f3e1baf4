format_version: 1
name: level_172
seed: 5000
corridor: {length: 29.5797, width: 6.0, height: 4.0, shade: 0.634}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.5797
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6308, texture_seed: 1672279964}
  passage: {shape: sphere, y: 1.0164, z: 1.6553, size: 2.1859}
  mesh: meshes/wall_00.obj
- x: 8.5152
  thickness: 0.3
  appearance: {shade: 0.1619, texture_seed: 2008823517}
  passage: {shape: cube, y: 0.5334, z: 2.6667, size: 1.6704}
  mesh: meshes/wall_01.obj
- x: 14.3095
  thickness: 0.3
  appearance: {shade: 0.7287, texture_seed: 1330269464}
  passage: {shape: sphere, y: -0.0652, z: 2.4199, size: 1.7764}
  mesh: meshes/wall_02.obj
- x: 19.4609
  thickness: 0.3
  appearance: {shade: 0.2251, texture_seed: 767845713}
  passage: {shape: cube, y: 0.4764, z: 2.7806, size: 1.7893}
  mesh: meshes/wall_03.obj
- x: 22.6797
  thickness: 0.3
  appearance: {shade: 0.883, texture_seed: 1041956046}
  passage: {shape: cube, y: -1.1313, z: 2.5248, size: 1.64}
  mesh: meshes/wall_04.obj
- x: 27.0297
  thickness: 0.3
  appearance: {shade: 0.3317, texture_seed: 1304098904}
  passage: {shape: sphere, y: 0.7034, z: 2.4492, size: 2.3214}
  mesh: meshes/wall_05.obj
