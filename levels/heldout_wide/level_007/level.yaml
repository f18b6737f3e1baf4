format_version: 1
name: level_007
seed: 5000
corridor: {length: 64.5067, width: 6.0, height: 4.0, shade: 0.6406}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 62.5067
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7851, texture_seed: 1924641817}
  passage: {shape: sphere, y: -1.3459, z: 1.5095, size: 1.1202}
  mesh: meshes/wall_00.obj
- x: 7.5867
  thickness: 0.3
  appearance: {shade: 0.1457, texture_seed: 537038460}
  passage: {shape: sphere, y: -0.1682, z: 1.4384, size: 1.8953}
  mesh: meshes/wall_01.obj
- x: 13.5681
  thickness: 0.3
  appearance: {shade: 0.7572, texture_seed: 1564895077}
  passage: {shape: cube, y: 1.3003, z: 1.607, size: 1.3454}
  mesh: meshes/wall_02.obj
- x: 16.9666
  thickness: 0.3
  appearance: {shade: 0.1344, texture_seed: 267247475}
  passage: {shape: cube, y: 0.6483, z: 2.3871, size: 2.2002}
  mesh: meshes/wall_03.obj
- x: 20.6755
  thickness: 0.3
  appearance: {shade: 0.7453, texture_seed: 966215299}
  passage: {shape: sphere, y: 0.308, z: 2.5769, size: 1.4483}
  mesh: meshes/wall_04.obj
- x: 25.6447
  thickness: 0.3
  appearance: {shade: 0.1883, texture_seed: 860947600}
  passage: {shape: cube, y: 0.8878, z: 1.2382, size: 2.0547}
  mesh: meshes/wall_05.obj
- x: 30.6439
  thickness: 0.3
  appearance: {shade: 0.8931, texture_seed: 1061270671}
  passage: {shape: sphere, y: -0.54, z: 1.4523, size: 2.2746}
  mesh: meshes/wall_06.obj
- x: 35.5148
  thickness: 0.3
  appearance: {shade: 0.0939, texture_seed: 1289720095}
  passage: {shape: cube, y: -0.1053, z: 2.4106, size: 2.343}
  mesh: meshes/wall_07.obj
- x: 40.7321
  thickness: 0.3
  appearance: {shade: 0.8212, texture_seed: 9692077}
  passage: {shape: cube, y: 0.0756, z: 2.6637, size: 1.7575}
  mesh: meshes/wall_08.obj
- x: 44.8991
  thickness: 0.3
  appearance: {shade: 0.2134, texture_seed: 1775351436}
  passage: {shape: sphere, y: -0.07, z: 2.6786, size: 1.6065}
  mesh: meshes/wall_09.obj
- x: 50.301
  thickness: 0.3
  appearance: {shade: 0.6934, texture_seed: 1854230826}
  passage: {shape: cube, y: -0.2557, z: 2.3557, size: 1.7776}
  mesh: meshes/wall_10.obj
- x: 53.7189
  thickness: 0.3
  appearance: {shade: 0.23, texture_seed: 133467149}
  passage: {shape: cube, y: 1.2542, z: 1.8108, size: 1.9403}
  mesh: meshes/wall_11.obj
- x: 58.1388
  thickness: 0.3
  appearance: {shade: 0.7733, texture_seed: 1673334700}
  passage: {shape: sphere, y: 0.8746, z: 2.1699, size: 2.0725}
  mesh: meshes/wall_12.obj
- x: 61.9567
  thickness: 0.3
  appearance: {shade: 0.1708, texture_seed: 805421249}
  passage: {shape: sphere, y: -0.3977, z: 1.3879, size: 1.8603}
  mesh: meshes/wall_13.obj
