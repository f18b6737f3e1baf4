format_version: 1
name: level_007
seed: 4000
corridor: {length: 24.8031, width: 6.0, height: 4.0, shade: 0.4609}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 22.8031
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2779, texture_seed: 2002855294}
  passage: {shape: cube, y: 0.7923, z: 1.4083, size: 2.0278}
  mesh: meshes/wall_00.obj
- x: 8.2883
  thickness: 0.3
  appearance: {shade: 0.7692, texture_seed: 2061220045}
  passage: {shape: sphere, y: -0.0758, z: 2.1431, size: 2.2033}
  mesh: meshes/wall_01.obj
- x: 11.5956
  thickness: 0.3
  appearance: {shade: 0.2263, texture_seed: 395656339}
  passage: {shape: sphere, y: -0.1006, z: 1.9246, size: 2.0497}
  mesh: meshes/wall_02.obj
- x: 15.3024
  thickness: 0.3
  appearance: {shade: 0.7973, texture_seed: 878949807}
  passage: {shape: sphere, y: 0.0807, z: 2.3549, size: 1.8942}
  mesh: meshes/wall_03.obj
- x: 18.6812
  thickness: 0.3
  appearance: {shade: 0.2206, texture_seed: 416234732}
  passage: {shape: sphere, y: 0.546, z: 2.1667, size: 1.9482}
  mesh: meshes/wall_04.obj
- x: 22.2531
  thickness: 0.3
  appearance: {shade: 0.8943, texture_seed: 830754494}
  passage: {shape: sphere, y: 1.1695, z: 1.9906, size: 2.3493}
  mesh: meshes/wall_05.obj
