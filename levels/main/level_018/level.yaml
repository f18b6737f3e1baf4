format_version: 1
name: level_018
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
  appearance: {shade: 0.2164, texture_seed: 1075911033}
  passage: {shape: cube, y: 1.1066, z: 1.278, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8174, texture_seed: 827698554}
  passage: {shape: cube, y: -0.047, z: 1.6507, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1883, texture_seed: 1053683792}
  passage: {shape: cube, y: -1.1638, z: 2.2064, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7691, texture_seed: 40196938}
  passage: {shape: cube, y: -0.4191, z: 2.138, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2751, texture_seed: 425496192}
  passage: {shape: cube, y: 0.0123, z: 1.5019, size: 2.0}
  mesh: meshes/wall_04.obj
