format_version: 1
name: level_003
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
  appearance: {shade: 0.2067, texture_seed: 1068075457}
  passage: {shape: sphere, y: -0.7224, z: 2.3063, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7664, texture_seed: 722846107}
  passage: {shape: sphere, y: -0.1468, z: 2.0886, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2084, texture_seed: 172483222}
  passage: {shape: sphere, y: 0.1893, z: 2.3255, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8077, texture_seed: 900274420}
  passage: {shape: sphere, y: -0.5541, z: 2.5746, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2975, texture_seed: 1850649760}
  passage: {shape: sphere, y: -0.5016, z: 2.1715, size: 2.0}
  mesh: meshes/wall_04.obj
