format_version: 1
name: level_043
seed: 5000
corridor: {length: 57.6563, width: 6.0, height: 4.0, shade: 0.48}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 55.6563
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8146, texture_seed: 93652934}
  passage: {shape: sphere, y: 1.3862, z: 2.5708, size: 2.2473}
  mesh: meshes/wall_00.obj
- x: 8.5026
  thickness: 0.3
  appearance: {shade: 0.2143, texture_seed: 884562478}
  passage: {shape: cube, y: 0.9706, z: 2.6409, size: 1.444}
  mesh: meshes/wall_01.obj
- x: 12.4964
  thickness: 0.3
  appearance: {shade: 0.6271, texture_seed: 1960962371}
  passage: {shape: cube, y: 1.4853, z: 2.7098, size: 1.3155}
  mesh: meshes/wall_02.obj
- x: 17.6335
  thickness: 0.3
  appearance: {shade: 0.1068, texture_seed: 1541921030}
  passage: {shape: sphere, y: 1.3564, z: 1.8845, size: 1.3641}
  mesh: meshes/wall_03.obj
- x: 22.5549
  thickness: 0.3
  appearance: {shade: 0.8421, texture_seed: 288862687}
  passage: {shape: sphere, y: -0.1701, z: 1.2785, size: 2.0499}
  mesh: meshes/wall_04.obj
- x: 26.2794
  thickness: 0.3
  appearance: {shade: 0.0896, texture_seed: 1466095556}
  passage: {shape: sphere, y: -1.467, z: 2.7442, size: 1.313}
  mesh: meshes/wall_05.obj
- x: 31.8495
  thickness: 0.3
  appearance: {shade: 0.7584, texture_seed: 1304102129}
  passage: {shape: cube, y: -0.8013, z: 1.8523, size: 2.191}
  mesh: meshes/wall_06.obj
- x: 35.6462
  thickness: 0.3
  appearance: {shade: 0.1337, texture_seed: 1872489537}
  passage: {shape: sphere, y: 0.1396, z: 1.4722, size: 1.4954}
  mesh: meshes/wall_07.obj
- x: 39.2939
  thickness: 0.3
  appearance: {shade: 0.6688, texture_seed: 853741094}
  passage: {shape: cube, y: -1.154, z: 2.3577, size: 2.0555}
  mesh: meshes/wall_08.obj
- x: 45.1563
  thickness: 0.3
  appearance: {shade: 0.0946, texture_seed: 1135200850}
  passage: {shape: cube, y: -1.0176, z: 1.6453, size: 2.0717}
  mesh: meshes/wall_09.obj
- x: 49.3416
  thickness: 0.3
  appearance: {shade: 0.7808, texture_seed: 890778042}
  passage: {shape: sphere, y: -0.7582, z: 1.5467, size: 2.1389}
  mesh: meshes/wall_10.obj
- x: 55.1063
  thickness: 0.3
  appearance: {shade: 0.2036, texture_seed: 1335191346}
  passage: {shape: sphere, y: -1.4842, z: 1.439, size: 1.3481}
  mesh: meshes/wall_11.obj
