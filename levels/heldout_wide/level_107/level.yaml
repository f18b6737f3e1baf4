format_version: 1
name: level_107
seed: 5000
corridor: {length: 65.2025, width: 6.0, height: 4.0, shade: 0.6659}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.2025
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3467, texture_seed: 535361799}
  passage: {shape: cube, y: -1.276, z: 1.9338, size: 1.4209}
  mesh: meshes/wall_00.obj
- x: 7.9811
  thickness: 0.3
  appearance: {shade: 0.8848, texture_seed: 1944020752}
  passage: {shape: sphere, y: 1.3988, z: 1.4881, size: 1.2675}
  mesh: meshes/wall_01.obj
- x: 13.5376
  thickness: 0.3
  appearance: {shade: 0.1329, texture_seed: 787288287}
  passage: {shape: sphere, y: -0.268, z: 2.126, size: 1.8459}
  mesh: meshes/wall_02.obj
- x: 17.4764
  thickness: 0.3
  appearance: {shade: 0.7129, texture_seed: 1470892956}
  passage: {shape: sphere, y: 1.0602, z: 1.8276, size: 1.668}
  mesh: meshes/wall_03.obj
- x: 23.0056
  thickness: 0.3
  appearance: {shade: 0.2157, texture_seed: 1217434303}
  passage: {shape: sphere, y: -0.5667, z: 2.1535, size: 1.7806}
  mesh: meshes/wall_04.obj
- x: 28.3852
  thickness: 0.3
  appearance: {shade: 0.796, texture_seed: 1572400223}
  passage: {shape: sphere, y: 0.0322, z: 2.0782, size: 1.8787}
  mesh: meshes/wall_05.obj
- x: 34.3184
  thickness: 0.3
  appearance: {shade: 0.3584, texture_seed: 2045218093}
  passage: {shape: sphere, y: -1.225, z: 2.3058, size: 1.605}
  mesh: meshes/wall_06.obj
- x: 37.6477
  thickness: 0.3
  appearance: {shade: 0.6135, texture_seed: 176100749}
  passage: {shape: cube, y: 0.8035, z: 1.506, size: 1.6699}
  mesh: meshes/wall_07.obj
- x: 42.2804
  thickness: 0.3
  appearance: {shade: 0.1621, texture_seed: 282648694}
  passage: {shape: sphere, y: 1.024, z: 1.9735, size: 1.9605}
  mesh: meshes/wall_08.obj
- x: 45.8059
  thickness: 0.3
  appearance: {shade: 0.5905, texture_seed: 891995683}
  passage: {shape: sphere, y: -1.1157, z: 2.08, size: 1.6311}
  mesh: meshes/wall_09.obj
- x: 51.1829
  thickness: 0.3
  appearance: {shade: 0.2448, texture_seed: 2135099078}
  passage: {shape: cube, y: 0.1438, z: 2.013, size: 2.0385}
  mesh: meshes/wall_10.obj
- x: 55.4547
  thickness: 0.3
  appearance: {shade: 0.7739, texture_seed: 1711817525}
  passage: {shape: sphere, y: -1.2366, z: 2.0905, size: 1.7066}
  mesh: meshes/wall_11.obj
- x: 58.6499
  thickness: 0.3
  appearance: {shade: 0.0801, texture_seed: 2093965372}
  passage: {shape: cube, y: -1.3869, z: 1.6319, size: 1.1247}
  mesh: meshes/wall_12.obj
- x: 62.6525
  thickness: 0.3
  appearance: {shade: 0.7777, texture_seed: 2102401765}
  passage: {shape: cube, y: -0.0405, z: 2.735, size: 1.7196}
  mesh: meshes/wall_13.obj
