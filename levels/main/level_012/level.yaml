format_version: 1
name: level_012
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
  appearance: {shade: 0.2195, texture_seed: 362920308}
  passage: {shape: cube, y: -0.6757, z: 1.4939, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7721, texture_seed: 562497631}
  passage: {shape: cube, y: -1.0159, z: 1.7941, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1658, texture_seed: 1868754930}
  passage: {shape: cube, y: -1.2314, z: 1.8967, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8381, texture_seed: 1305661975}
  passage: {shape: cube, y: -1.1412, z: 2.4189, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2902, texture_seed: 2088808839}
  passage: {shape: cube, y: -0.515, z: 2.6451, size: 2.0}
  mesh: meshes/wall_04.obj
