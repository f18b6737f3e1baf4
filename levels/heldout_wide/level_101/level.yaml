format_version: 1
name: level_101
seed: 5000
corridor: {length: 18.9172, width: 6.0, height: 4.0, shade: 0.6231}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.9172
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8959, texture_seed: 1336262868}
  passage: {shape: sphere, y: 0.9649, z: 1.4317, size: 1.6225}
  mesh: meshes/wall_00.obj
- x: 8.368
  thickness: 0.3
  appearance: {shade: 0.1771, texture_seed: 1829630107}
  passage: {shape: sphere, y: 0.067, z: 2.3052, size: 2.2725}
  mesh: meshes/wall_01.obj
- x: 11.835
  thickness: 0.3
  appearance: {shade: 0.8943, texture_seed: 534151896}
  passage: {shape: cube, y: 1.4721, z: 1.7539, size: 1.0988}
  mesh: meshes/wall_02.obj
- x: 16.3672
  thickness: 0.3
  appearance: {shade: 0.3572, texture_seed: 227834985}
  passage: {shape: sphere, y: -1.2021, z: 2.4824, size: 1.4794}
  mesh: meshes/wall_03.obj
