format_version: 1
name: level_045
seed: 5000
corridor: {length: 50.4853, width: 6.0, height: 4.0, shade: 0.654}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 48.4853
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3482, texture_seed: 1034040722}
  passage: {shape: sphere, y: 1.3218, z: 2.2631, size: 2.3535}
  mesh: meshes/wall_00.obj
- x: 7.5483
  thickness: 0.3
  appearance: {shade: 0.7263, texture_seed: 1293656963}
  passage: {shape: sphere, y: -1.2327, z: 2.132, size: 2.03}
  mesh: meshes/wall_01.obj
- x: 12.1614
  thickness: 0.3
  appearance: {shade: 0.206, texture_seed: 1815204777}
  passage: {shape: sphere, y: -0.8787, z: 2.3911, size: 1.2162}
  mesh: meshes/wall_02.obj
- x: 17.5562
  thickness: 0.3
  appearance: {shade: 0.7885, texture_seed: 579069661}
  passage: {shape: sphere, y: -0.4927, z: 1.8569, size: 2.3024}
  mesh: meshes/wall_03.obj
- x: 23.4132
  thickness: 0.3
  appearance: {shade: 0.2223, texture_seed: 1142701071}
  passage: {shape: sphere, y: 1.1884, z: 1.542, size: 1.5099}
  mesh: meshes/wall_04.obj
- x: 28.0331
  thickness: 0.3
  appearance: {shade: 0.6654, texture_seed: 581620281}
  passage: {shape: cube, y: -0.3006, z: 1.6386, size: 1.2008}
  mesh: meshes/wall_05.obj
- x: 31.6575
  thickness: 0.3
  appearance: {shade: 0.3482, texture_seed: 164007334}
  passage: {shape: sphere, y: -1.3296, z: 1.2889, size: 2.002}
  mesh: meshes/wall_06.obj
- x: 34.8245
  thickness: 0.3
  appearance: {shade: 0.7541, texture_seed: 1476855131}
  passage: {shape: cube, y: -0.3322, z: 2.0178, size: 1.4575}
  mesh: meshes/wall_07.obj
- x: 39.5081
  thickness: 0.3
  appearance: {shade: 0.3396, texture_seed: 1360188635}
  passage: {shape: cube, y: -1.0469, z: 1.628, size: 2.3793}
  mesh: meshes/wall_08.obj
- x: 44.1911
  thickness: 0.3
  appearance: {shade: 0.5877, texture_seed: 375121073}
  passage: {shape: cube, y: -1.3717, z: 1.9771, size: 1.9147}
  mesh: meshes/wall_09.obj
- x: 47.9353
  thickness: 0.3
  appearance: {shade: 0.3196, texture_seed: 746456280}
  passage: {shape: cube, y: -1.4396, z: 1.213, size: 1.3463}
  mesh: meshes/wall_10.obj
