format_version: 1
name: level_118
seed: 5000
corridor: {length: 70.9561, width: 6.0, height: 4.0, shade: 0.5336}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 68.9561
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7531, texture_seed: 835513651}
  passage: {shape: sphere, y: -0.2065, z: 2.3297, size: 1.7265}
  mesh: meshes/wall_00.obj
- x: 8.8083
  thickness: 0.3
  appearance: {shade: 0.3073, texture_seed: 1185699247}
  passage: {shape: sphere, y: -0.8212, z: 1.4368, size: 2.0311}
  mesh: meshes/wall_01.obj
- x: 14.7527
  thickness: 0.3
  appearance: {shade: 0.8788, texture_seed: 765517122}
  passage: {shape: sphere, y: 0.9108, z: 2.3399, size: 2.1711}
  mesh: meshes/wall_02.obj
- x: 18.7203
  thickness: 0.3
  appearance: {shade: 0.3153, texture_seed: 1506146539}
  passage: {shape: cube, y: 0.2741, z: 2.0906, size: 1.9043}
  mesh: meshes/wall_03.obj
- x: 24.4757
  thickness: 0.3
  appearance: {shade: 0.778, texture_seed: 396141669}
  passage: {shape: sphere, y: 0.3612, z: 1.9692, size: 2.1956}
  mesh: meshes/wall_04.obj
- x: 29.7954
  thickness: 0.3
  appearance: {shade: 0.2409, texture_seed: 243555248}
  passage: {shape: cube, y: -0.2468, z: 1.9651, size: 2.1253}
  mesh: meshes/wall_05.obj
- x: 32.9095
  thickness: 0.3
  appearance: {shade: 0.8332, texture_seed: 1472085313}
  passage: {shape: cube, y: 1.1531, z: 1.7737, size: 1.7144}
  mesh: meshes/wall_06.obj
- x: 38.6632
  thickness: 0.3
  appearance: {shade: 0.0947, texture_seed: 1389741744}
  passage: {shape: sphere, y: -0.1556, z: 2.4714, size: 2.072}
  mesh: meshes/wall_07.obj
- x: 44.5589
  thickness: 0.3
  appearance: {shade: 0.7154, texture_seed: 365627872}
  passage: {shape: cube, y: 0.4311, z: 1.3185, size: 1.4309}
  mesh: meshes/wall_08.obj
- x: 48.9294
  thickness: 0.3
  appearance: {shade: 0.1499, texture_seed: 524061642}
  passage: {shape: cube, y: -0.9449, z: 2.4135, size: 1.5707}
  mesh: meshes/wall_09.obj
- x: 52.853
  thickness: 0.3
  appearance: {shade: 0.665, texture_seed: 881420590}
  passage: {shape: sphere, y: 0.0339, z: 2.0179, size: 2.333}
  mesh: meshes/wall_10.obj
- x: 56.8147
  thickness: 0.3
  appearance: {shade: 0.1022, texture_seed: 729352632}
  passage: {shape: sphere, y: -1.1785, z: 1.201, size: 1.2979}
  mesh: meshes/wall_11.obj
- x: 62.6022
  thickness: 0.3
  appearance: {shade: 0.797, texture_seed: 1283865132}
  passage: {shape: sphere, y: -0.1513, z: 2.2535, size: 1.8782}
  mesh: meshes/wall_12.obj
- x: 68.4061
  thickness: 0.3
  appearance: {shade: 0.3298, texture_seed: 390718435}
  passage: {shape: cube, y: 0.6809, z: 1.7426, size: 1.3309}
  mesh: meshes/wall_13.obj
