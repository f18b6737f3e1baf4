format_version: 1
name: level_002
seed: 4000
corridor: {length: 34.0729, width: 6.0, height: 4.0, shade: 0.6773}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.0729
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2653, texture_seed: 686496611}
  passage: {shape: sphere, y: -0.5163, z: 2.5946, size: 2.1431}
  mesh: meshes/wall_00.obj
- x: 8.1047
  thickness: 0.3
  appearance: {shade: 0.6389, texture_seed: 1274242788}
  passage: {shape: sphere, y: -0.8125, z: 1.8692, size: 1.8703}
  mesh: meshes/wall_01.obj
- x: 12.0858
  thickness: 0.3
  appearance: {shade: 0.3301, texture_seed: 409997938}
  passage: {shape: cube, y: 0.1687, z: 1.5713, size: 1.8987}
  mesh: meshes/wall_02.obj
- x: 16.7501
  thickness: 0.3
  appearance: {shade: 0.6336, texture_seed: 1555199306}
  passage: {shape: cube, y: 0.0378, z: 2.0767, size: 1.6502}
  mesh: meshes/wall_03.obj
- x: 20.6742
  thickness: 0.3
  appearance: {shade: 0.2625, texture_seed: 620083861}
  passage: {shape: cube, y: 0.5862, z: 1.7159, size: 2.1651}
  mesh: meshes/wall_04.obj
- x: 23.9501
  thickness: 0.3
  appearance: {shade: 0.8256, texture_seed: 958467942}
  passage: {shape: sphere, y: -0.2085, z: 1.4497, size: 1.886}
  mesh: meshes/wall_05.obj
- x: 28.3784
  thickness: 0.3
  appearance: {shade: 0.2459, texture_seed: 209470482}
  passage: {shape: cube, y: -0.2177, z: 1.6608, size: 2.079}
  mesh: meshes/wall_06.obj
- x: 31.5229
  thickness: 0.3
  appearance: {shade: 0.615, texture_seed: 71622697}
  passage: {shape: cube, y: -1.212, z: 2.1499, size: 2.3483}
  mesh: meshes/wall_07.obj
