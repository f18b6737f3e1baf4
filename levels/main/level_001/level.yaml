format_version: 1
name: level_001
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2459, texture_seed: 1313979142}
  passage: {shape: cube, y: -1.2905, z: 1.7192, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7215, texture_seed: 2133196172}
  passage: {shape: cube, y: -1.078, z: 2.4185, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1549, texture_seed: 280235945}
  passage: {shape: cube, y: -1.2229, z: 2.1477, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6615, texture_seed: 8600636}
  passage: {shape: cube, y: -1.1648, z: 1.3518, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1207, texture_seed: 1117280618}
  passage: {shape: cube, y: -0.8923, z: 1.8083, size: 2.0}
  mesh: meshes/wall_04.obj
