format_version: 1
name: level_040
seed: 4000
corridor: {length: 15.1071, width: 6.0, height: 4.0, shade: 0.4064}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 13.1071
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8207, texture_seed: 1485221519}
  passage: {shape: cube, y: -0.3169, z: 1.7177, size: 2.0599}
  mesh: meshes/wall_00.obj
- x: 7.7539
  thickness: 0.3
  appearance: {shade: 0.149, texture_seed: 1760330438}
  passage: {shape: sphere, y: 0.1173, z: 1.2968, size: 1.7845}
  mesh: meshes/wall_01.obj
- x: 12.5571
  thickness: 0.3
  appearance: {shade: 0.7413, texture_seed: 569650495}
  passage: {shape: cube, y: 0.028, z: 2.0041, size: 2.1925}
  mesh: meshes/wall_02.obj
