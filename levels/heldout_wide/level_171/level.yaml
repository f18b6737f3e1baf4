format_version: 1
name: level_171
seed: 5000
corridor: {length: 13.0432, width: 6.0, height: 4.0, shade: 0.4459}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.0432
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7804, texture_seed: 1121301042}
  passage: {shape: sphere, y: -0.6973, z: 2.0201, size: 2.0768}
  mesh: meshes/wall_00.obj
- x: 6.6843
  thickness: 0.3
  appearance: {shade: 0.149, texture_seed: 696695997}
  passage: {shape: cube, y: -1.0153, z: 1.4479, size: 1.961}
  mesh: meshes/wall_01.obj
- x: 10.4932
  thickness: 0.3
  appearance: {shade: 0.7033, texture_seed: 1330026088}
  passage: {shape: cube, y: 1.1346, z: 2.6172, size: 1.8292}
  mesh: meshes/wall_02.obj
