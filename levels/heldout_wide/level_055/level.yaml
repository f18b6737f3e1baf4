format_version: 1
name: level_055
seed: 5000
corridor: {length: 15.1227, width: 6.0, height: 4.0, shade: 0.5278}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 13.1227
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8291, texture_seed: 1426182927}
  passage: {shape: sphere, y: -0.0638, z: 2.252, size: 2.1935}
  mesh: meshes/wall_00.obj
- x: 8.3278
  thickness: 0.3
  appearance: {shade: 0.0811, texture_seed: 1772839878}
  passage: {shape: cube, y: 1.4138, z: 1.7207, size: 1.1359}
  mesh: meshes/wall_01.obj
- x: 12.5727
  thickness: 0.3
  appearance: {shade: 0.7315, texture_seed: 1733687360}
  passage: {shape: sphere, y: -0.0059, z: 2.5677, size: 2.3745}
  mesh: meshes/wall_02.obj
