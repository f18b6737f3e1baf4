format_version: 1
name: level_016
seed: 5000
corridor: {length: 25.2273, width: 6.0, height: 4.0, shade: 0.4353}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.2273
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8941, texture_seed: 117243964}
  passage: {shape: sphere, y: 0.5741, z: 1.8804, size: 2.2749}
  mesh: meshes/wall_00.obj
- x: 7.5197
  thickness: 0.3
  appearance: {shade: 0.2283, texture_seed: 1508354833}
  passage: {shape: sphere, y: 1.4851, z: 2.2707, size: 1.1513}
  mesh: meshes/wall_01.obj
- x: 12.1518
  thickness: 0.3
  appearance: {shade: 0.858, texture_seed: 563272694}
  passage: {shape: sphere, y: -0.3208, z: 1.3772, size: 2.1499}
  mesh: meshes/wall_02.obj
- x: 17.8963
  thickness: 0.3
  appearance: {shade: 0.1952, texture_seed: 919925915}
  passage: {shape: cube, y: -0.7795, z: 1.8407, size: 1.1818}
  mesh: meshes/wall_03.obj
- x: 22.6773
  thickness: 0.3
  appearance: {shade: 0.7396, texture_seed: 1866403135}
  passage: {shape: cube, y: -0.3139, z: 1.8935, size: 1.7525}
  mesh: meshes/wall_04.obj
