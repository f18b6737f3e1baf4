format_version: 1
name: level_043
seed: 4000
corridor: {length: 35.4812, width: 6.0, height: 4.0, shade: 0.5727}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.4812
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7824, texture_seed: 770673658}
  passage: {shape: sphere, y: -1.4199, z: 1.9117, size: 2.2182}
  mesh: meshes/wall_00.obj
- x: 6.7744
  thickness: 0.3
  appearance: {shade: 0.1999, texture_seed: 1372783834}
  passage: {shape: cube, y: -0.2411, z: 2.1016, size: 2.0901}
  mesh: meshes/wall_01.obj
- x: 10.1699
  thickness: 0.3
  appearance: {shade: 0.8411, texture_seed: 1226615769}
  passage: {shape: cube, y: 0.6231, z: 1.5831, size: 1.8898}
  mesh: meshes/wall_02.obj
- x: 14.4583
  thickness: 0.3
  appearance: {shade: 0.3358, texture_seed: 1182066148}
  passage: {shape: cube, y: -0.2349, z: 1.812, size: 1.9338}
  mesh: meshes/wall_03.obj
- x: 19.1976
  thickness: 0.3
  appearance: {shade: 0.7846, texture_seed: 1520691486}
  passage: {shape: cube, y: -1.3615, z: 2.1428, size: 1.6476}
  mesh: meshes/wall_04.obj
- x: 23.4987
  thickness: 0.3
  appearance: {shade: 0.0878, texture_seed: 889000278}
  passage: {shape: cube, y: -0.5552, z: 2.2865, size: 1.866}
  mesh: meshes/wall_05.obj
- x: 28.0964
  thickness: 0.3
  appearance: {shade: 0.689, texture_seed: 864024341}
  passage: {shape: cube, y: -0.0406, z: 1.8979, size: 2.1088}
  mesh: meshes/wall_06.obj
- x: 32.9312
  thickness: 0.3
  appearance: {shade: 0.2315, texture_seed: 386931770}
  passage: {shape: cube, y: -0.031, z: 2.0951, size: 2.2948}
  mesh: meshes/wall_07.obj
