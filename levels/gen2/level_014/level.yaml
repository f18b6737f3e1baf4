format_version: 1
name: level_014
seed: 3000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2887, texture_seed: 2060480548}
  passage: {shape: sphere, y: 1.2635, z: 1.8079, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7885, texture_seed: 1156347572}
  passage: {shape: sphere, y: 1.3637, z: 1.6722, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2745, texture_seed: 984985237}
  passage: {shape: sphere, y: 0.6609, z: 1.792, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8148, texture_seed: 1339708443}
  passage: {shape: sphere, y: 0.834, z: 2.3637, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1746, texture_seed: 111634560}
  passage: {shape: sphere, y: 1.0051, z: 2.2234, size: 2.0}
  mesh: meshes/wall_04.obj
