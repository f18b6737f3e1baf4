format_version: 1
name: level_005
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1911, texture_seed: 542053551}
  passage: {shape: cube, y: -0.6244, z: 1.4664, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6814, texture_seed: 474766247}
  passage: {shape: cube, y: 0.0171, z: 1.7484, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1771, texture_seed: 1216959398}
  passage: {shape: cube, y: -1.1581, z: 1.9163, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7504, texture_seed: 186379244}
  passage: {shape: cube, y: -1.4161, z: 2.5299, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1889, texture_seed: 1843073783}
  passage: {shape: cube, y: -0.4607, z: 2.0809, size: 2.0}
  mesh: meshes/wall_04.obj
