format_version: 1
name: level_142
seed: 5000
corridor: {length: 34.1299, width: 6.0, height: 4.0, shade: 0.5631}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.1299
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8109, texture_seed: 1767722996}
  passage: {shape: sphere, y: 0.834, z: 1.3193, size: 1.7626}
  mesh: meshes/wall_00.obj
- x: 8.8702
  thickness: 0.3
  appearance: {shade: 0.1492, texture_seed: 788945103}
  passage: {shape: sphere, y: 0.045, z: 2.6419, size: 1.7532}
  mesh: meshes/wall_01.obj
- x: 13.7892
  thickness: 0.3
  appearance: {shade: 0.8411, texture_seed: 136202}
  passage: {shape: cube, y: -0.9, z: 1.8558, size: 1.7633}
  mesh: meshes/wall_02.obj
- x: 19.5219
  thickness: 0.3
  appearance: {shade: 0.2056, texture_seed: 823151470}
  passage: {shape: cube, y: -1.0889, z: 1.5248, size: 1.0665}
  mesh: meshes/wall_03.obj
- x: 22.8031
  thickness: 0.3
  appearance: {shade: 0.6828, texture_seed: 491306733}
  passage: {shape: sphere, y: 0.6968, z: 2.5269, size: 1.8135}
  mesh: meshes/wall_04.obj
- x: 27.4166
  thickness: 0.3
  appearance: {shade: 0.1802, texture_seed: 246946283}
  passage: {shape: sphere, y: -0.2841, z: 1.4646, size: 2.3155}
  mesh: meshes/wall_05.obj
- x: 31.5799
  thickness: 0.3
  appearance: {shade: 0.5949, texture_seed: 585991529}
  passage: {shape: sphere, y: -1.4551, z: 2.1695, size: 2.384}
  mesh: meshes/wall_06.obj
