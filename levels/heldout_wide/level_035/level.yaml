format_version: 1
name: level_035
seed: 5000
corridor: {length: 65.4607, width: 6.0, height: 4.0, shade: 0.4127}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.4607
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2443, texture_seed: 702147575}
  passage: {shape: sphere, y: -0.7281, z: 2.5367, size: 1.3381}
  mesh: meshes/wall_00.obj
- x: 9.1055
  thickness: 0.3
  appearance: {shade: 0.6674, texture_seed: 1640808215}
  passage: {shape: sphere, y: -0.8869, z: 1.9389, size: 1.3422}
  mesh: meshes/wall_01.obj
- x: 12.7202
  thickness: 0.3
  appearance: {shade: 0.0858, texture_seed: 1715219746}
  passage: {shape: cube, y: 0.989, z: 2.5118, size: 2.1827}
  mesh: meshes/wall_02.obj
- x: 17.8653
  thickness: 0.3
  appearance: {shade: 0.7804, texture_seed: 1934737159}
  passage: {shape: cube, y: -0.3184, z: 2.5524, size: 1.6755}
  mesh: meshes/wall_03.obj
- x: 22.7573
  thickness: 0.3
  appearance: {shade: 0.1964, texture_seed: 1274126267}
  passage: {shape: cube, y: -1.1493, z: 2.2084, size: 2.2219}
  mesh: meshes/wall_04.obj
- x: 26.3735
  thickness: 0.3
  appearance: {shade: 0.8738, texture_seed: 1740483083}
  passage: {shape: sphere, y: -1.4425, z: 2.225, size: 1.4097}
  mesh: meshes/wall_05.obj
- x: 31.2952
  thickness: 0.3
  appearance: {shade: 0.3344, texture_seed: 1489786528}
  passage: {shape: sphere, y: 1.1849, z: 1.3359, size: 1.125}
  mesh: meshes/wall_06.obj
- x: 35.6386
  thickness: 0.3
  appearance: {shade: 0.6348, texture_seed: 36693480}
  passage: {shape: sphere, y: -1.316, z: 1.5203, size: 1.1291}
  mesh: meshes/wall_07.obj
- x: 40.2019
  thickness: 0.3
  appearance: {shade: 0.1692, texture_seed: 1155757027}
  passage: {shape: cube, y: -0.7035, z: 2.2577, size: 1.0545}
  mesh: meshes/wall_08.obj
- x: 44.2522
  thickness: 0.3
  appearance: {shade: 0.6141, texture_seed: 1825951832}
  passage: {shape: sphere, y: 0.5896, z: 2.6987, size: 1.7767}
  mesh: meshes/wall_09.obj
- x: 47.3425
  thickness: 0.3
  appearance: {shade: 0.2825, texture_seed: 658648188}
  passage: {shape: sphere, y: -1.472, z: 2.3338, size: 2.2982}
  mesh: meshes/wall_10.obj
- x: 52.2765
  thickness: 0.3
  appearance: {shade: 0.6509, texture_seed: 1553382084}
  passage: {shape: sphere, y: 0.782, z: 1.8992, size: 2.3516}
  mesh: meshes/wall_11.obj
- x: 57.8474
  thickness: 0.3
  appearance: {shade: 0.1232, texture_seed: 345741556}
  passage: {shape: sphere, y: -0.9006, z: 1.2631, size: 1.577}
  mesh: meshes/wall_12.obj
- x: 62.9107
  thickness: 0.3
  appearance: {shade: 0.8745, texture_seed: 80324229}
  passage: {shape: cube, y: -0.785, z: 1.7239, size: 2.3452}
  mesh: meshes/wall_13.obj
