format_version: 1
name: level_001
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2595, texture_seed: 2031925423}
  passage: {shape: cube, y: -0.998, z: 2.7469, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7348, texture_seed: 417314191}
  passage: {shape: cube, y: 0.187, z: 1.9604, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1317, texture_seed: 1021274248}
  passage: {shape: cube, y: 0.5761, z: 1.2678, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8212, texture_seed: 1615237854}
  passage: {shape: cube, y: 0.5491, z: 1.4504, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2727, texture_seed: 781578845}
  passage: {shape: cube, y: -0.4516, z: 1.7851, size: 2.0}
  mesh: meshes/wall_04.obj
