format_version: 1
name: level_056
seed: 5000
corridor: {length: 58.0813, width: 6.0, height: 4.0, shade: 0.6544}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 56.0813
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8823, texture_seed: 1701387955}
  passage: {shape: sphere, y: 0.7267, z: 1.6435, size: 1.3808}
  mesh: meshes/wall_00.obj
- x: 6.8422
  thickness: 0.3
  appearance: {shade: 0.1188, texture_seed: 446173111}
  passage: {shape: sphere, y: 0.5033, z: 1.5813, size: 1.4968}
  mesh: meshes/wall_01.obj
- x: 10.2045
  thickness: 0.3
  appearance: {shade: 0.8285, texture_seed: 1843879328}
  passage: {shape: cube, y: -0.5833, z: 1.8621, size: 1.7942}
  mesh: meshes/wall_02.obj
- x: 16.0074
  thickness: 0.3
  appearance: {shade: 0.2098, texture_seed: 1525699728}
  passage: {shape: sphere, y: 0.3547, z: 1.4253, size: 1.8451}
  mesh: meshes/wall_03.obj
- x: 19.2674
  thickness: 0.3
  appearance: {shade: 0.6777, texture_seed: 1187627511}
  passage: {shape: cube, y: -1.2309, z: 2.1073, size: 1.651}
  mesh: meshes/wall_04.obj
- x: 22.4462
  thickness: 0.3
  appearance: {shade: 0.332, texture_seed: 983587442}
  passage: {shape: sphere, y: 0.9765, z: 1.7498, size: 1.8376}
  mesh: meshes/wall_05.obj
- x: 27.3327
  thickness: 0.3
  appearance: {shade: 0.7369, texture_seed: 185149738}
  passage: {shape: sphere, y: -1.3388, z: 2.3797, size: 1.684}
  mesh: meshes/wall_06.obj
- x: 31.8361
  thickness: 0.3
  appearance: {shade: 0.1273, texture_seed: 1639756153}
  passage: {shape: sphere, y: 0.063, z: 2.3814, size: 1.689}
  mesh: meshes/wall_07.obj
- x: 37.5324
  thickness: 0.3
  appearance: {shade: 0.6956, texture_seed: 2037480233}
  passage: {shape: sphere, y: 0.7881, z: 1.3327, size: 1.9666}
  mesh: meshes/wall_08.obj
- x: 41.7887
  thickness: 0.3
  appearance: {shade: 0.2246, texture_seed: 1032974805}
  passage: {shape: cube, y: 1.2406, z: 2.2906, size: 1.1196}
  mesh: meshes/wall_09.obj
- x: 46.6325
  thickness: 0.3
  appearance: {shade: 0.6936, texture_seed: 1507974246}
  passage: {shape: sphere, y: 0.1629, z: 1.4448, size: 1.8316}
  mesh: meshes/wall_10.obj
- x: 50.0584
  thickness: 0.3
  appearance: {shade: 0.2148, texture_seed: 1652680314}
  passage: {shape: sphere, y: 0.5405, z: 2.1129, size: 1.2751}
  mesh: meshes/wall_11.obj
- x: 55.5313
  thickness: 0.3
  appearance: {shade: 0.6258, texture_seed: 2071332438}
  passage: {shape: cube, y: -0.5407, z: 1.9583, size: 2.3523}
  mesh: meshes/wall_12.obj
