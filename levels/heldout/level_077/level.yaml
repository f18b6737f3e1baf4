format_version: 1
name: level_077
seed: 4000
corridor: {length: 30.1768, width: 6.0, height: 4.0, shade: 0.5255}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 28.1768
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8406, texture_seed: 373660388}
  passage: {shape: cube, y: 0.0171, z: 2.4204, size: 1.9718}
  mesh: meshes/wall_00.obj
- x: 7.1879
  thickness: 0.3
  appearance: {shade: 0.3235, texture_seed: 1992489975}
  passage: {shape: cube, y: -1.0121, z: 2.0217, size: 1.7529}
  mesh: meshes/wall_01.obj
- x: 11.9634
  thickness: 0.3
  appearance: {shade: 0.6703, texture_seed: 2074274481}
  passage: {shape: sphere, y: 0.0767, z: 1.4263, size: 2.3787}
  mesh: meshes/wall_02.obj
- x: 15.9476
  thickness: 0.3
  appearance: {shade: 0.086, texture_seed: 1182044251}
  passage: {shape: sphere, y: 1.1387, z: 2.1556, size: 1.8821}
  mesh: meshes/wall_03.obj
- x: 20.207
  thickness: 0.3
  appearance: {shade: 0.7107, texture_seed: 1122355388}
  passage: {shape: cube, y: 0.8834, z: 2.3646, size: 2.1151}
  mesh: meshes/wall_04.obj
- x: 24.3525
  thickness: 0.3
  appearance: {shade: 0.2727, texture_seed: 1636855448}
  passage: {shape: cube, y: -0.2514, z: 1.7707, size: 1.8907}
  mesh: meshes/wall_05.obj
- x: 27.6268
  thickness: 0.3
  appearance: {shade: 0.8198, texture_seed: 656667009}
  passage: {shape: sphere, y: -0.8913, z: 2.2299, size: 1.7727}
  mesh: meshes/wall_06.obj
