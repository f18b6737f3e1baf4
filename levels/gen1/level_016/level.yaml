format_version: 1
name: level_016
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2307, texture_seed: 920938163}
  passage: {shape: cube, y: -0.9298, z: 1.4196, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.663, texture_seed: 1355224939}
  passage: {shape: cube, y: -0.9757, z: 1.9771, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2031, texture_seed: 1603152996}
  passage: {shape: cube, y: -0.9164, z: 1.4601, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7186, texture_seed: 959688450}
  passage: {shape: cube, y: -0.2795, z: 1.5274, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2544, texture_seed: 298482708}
  passage: {shape: cube, y: -1.2565, z: 2.1861, size: 2.0}
  mesh: meshes/wall_04.obj
