format_version: 1
name: level_016
seed: 4000
corridor: {length: 22.0893, width: 6.0, height: 4.0, shade: 0.5271}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.0893
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6729, texture_seed: 1509485282}
  passage: {shape: cube, y: 0.4671, z: 1.335, size: 1.6545}
  mesh: meshes/wall_00.obj
- x: 8.5707
  thickness: 0.3
  appearance: {shade: 0.1789, texture_seed: 854452037}
  passage: {shape: cube, y: -0.3515, z: 1.6724, size: 2.3557}
  mesh: meshes/wall_01.obj
- x: 11.6055
  thickness: 0.3
  appearance: {shade: 0.7096, texture_seed: 198567329}
  passage: {shape: sphere, y: 0.6193, z: 2.4593, size: 2.2768}
  mesh: meshes/wall_02.obj
- x: 15.3432
  thickness: 0.3
  appearance: {shade: 0.2419, texture_seed: 842886185}
  passage: {shape: sphere, y: 0.8908, z: 2.5344, size: 1.6484}
  mesh: meshes/wall_03.obj
- x: 19.5393
  thickness: 0.3
  appearance: {shade: 0.6211, texture_seed: 623066658}
  passage: {shape: cube, y: 0.599, z: 2.0317, size: 1.7191}
  mesh: meshes/wall_04.obj
