format_version: 1
name: level_134
seed: 5000
corridor: {length: 49.4644, width: 6.0, height: 4.0, shade: 0.5803}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.4644
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.714, texture_seed: 1085142084}
  passage: {shape: sphere, y: -0.8838, z: 1.2545, size: 1.8581}
  mesh: meshes/wall_00.obj
- x: 9.4696
  thickness: 0.3
  appearance: {shade: 0.2777, texture_seed: 357335182}
  passage: {shape: sphere, y: 0.2698, z: 1.3438, size: 1.4505}
  mesh: meshes/wall_01.obj
- x: 13.9394
  thickness: 0.3
  appearance: {shade: 0.866, texture_seed: 1581736867}
  passage: {shape: sphere, y: -0.8089, z: 1.6876, size: 2.3134}
  mesh: meshes/wall_02.obj
- x: 19.9113
  thickness: 0.3
  appearance: {shade: 0.1569, texture_seed: 639265189}
  passage: {shape: cube, y: 1.0603, z: 2.371, size: 1.4951}
  mesh: meshes/wall_03.obj
- x: 24.4649
  thickness: 0.3
  appearance: {shade: 0.6747, texture_seed: 432358615}
  passage: {shape: sphere, y: -1.0715, z: 2.265, size: 1.8325}
  mesh: meshes/wall_04.obj
- x: 29.143
  thickness: 0.3
  appearance: {shade: 0.3263, texture_seed: 12554091}
  passage: {shape: sphere, y: 1.1967, z: 2.7035, size: 1.8168}
  mesh: meshes/wall_05.obj
- x: 34.089
  thickness: 0.3
  appearance: {shade: 0.8989, texture_seed: 1297596801}
  passage: {shape: cube, y: -0.1773, z: 2.0827, size: 2.3621}
  mesh: meshes/wall_06.obj
- x: 37.4998
  thickness: 0.3
  appearance: {shade: 0.3279, texture_seed: 1124857553}
  passage: {shape: cube, y: -0.8208, z: 1.7968, size: 1.4863}
  mesh: meshes/wall_07.obj
- x: 41.5527
  thickness: 0.3
  appearance: {shade: 0.6299, texture_seed: 1199211912}
  passage: {shape: sphere, y: -0.066, z: 2.6915, size: 1.1575}
  mesh: meshes/wall_08.obj
- x: 46.9144
  thickness: 0.3
  appearance: {shade: 0.1077, texture_seed: 1819231641}
  passage: {shape: cube, y: -0.7129, z: 1.4792, size: 2.1441}
  mesh: meshes/wall_09.obj
