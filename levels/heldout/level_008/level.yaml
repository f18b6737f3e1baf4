format_version: 1
name: level_008
seed: 4000
corridor: {length: 13.9632, width: 6.0, height: 4.0, shade: 0.5589}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.9632
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.766, texture_seed: 1557160304}
  passage: {shape: sphere, y: -1.4755, z: 2.2124, size: 1.8836}
  mesh: meshes/wall_00.obj
- x: 8.018
  thickness: 0.3
  appearance: {shade: 0.31, texture_seed: 827361744}
  passage: {shape: sphere, y: -1.0772, z: 1.7515, size: 1.6045}
  mesh: meshes/wall_01.obj
- x: 11.4132
  thickness: 0.3
  appearance: {shade: 0.8763, texture_seed: 30258505}
  passage: {shape: sphere, y: -0.7926, z: 1.9708, size: 2.0985}
  mesh: meshes/wall_02.obj
