format_version: 1
name: level_170
seed: 5000
corridor: {length: 46.3296, width: 6.0, height: 4.0, shade: 0.4844}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 44.3296
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7993, texture_seed: 1889943040}
  passage: {shape: sphere, y: -0.5418, z: 1.7701, size: 1.1802}
  mesh: meshes/wall_00.obj
- x: 7.8283
  thickness: 0.3
  appearance: {shade: 0.1005, texture_seed: 1249151630}
  passage: {shape: sphere, y: 1.2476, z: 1.8904, size: 2.2769}
  mesh: meshes/wall_01.obj
- x: 12.598
  thickness: 0.3
  appearance: {shade: 0.6946, texture_seed: 1917614643}
  passage: {shape: cube, y: -0.2492, z: 1.6075, size: 1.8398}
  mesh: meshes/wall_02.obj
- x: 18.3926
  thickness: 0.3
  appearance: {shade: 0.0891, texture_seed: 1234543461}
  passage: {shape: cube, y: -0.7332, z: 2.5361, size: 2.0788}
  mesh: meshes/wall_03.obj
- x: 23.0663
  thickness: 0.3
  appearance: {shade: 0.5866, texture_seed: 1915983345}
  passage: {shape: sphere, y: 0.211, z: 2.1825, size: 1.09}
  mesh: meshes/wall_04.obj
- x: 26.711
  thickness: 0.3
  appearance: {shade: 0.3346, texture_seed: 1178426454}
  passage: {shape: cube, y: -0.7305, z: 2.1769, size: 1.055}
  mesh: meshes/wall_05.obj
- x: 29.8783
  thickness: 0.3
  appearance: {shade: 0.6306, texture_seed: 981428273}
  passage: {shape: cube, y: 0.6975, z: 1.8059, size: 1.2104}
  mesh: meshes/wall_06.obj
- x: 34.9014
  thickness: 0.3
  appearance: {shade: 0.2134, texture_seed: 428615692}
  passage: {shape: cube, y: 1.2302, z: 2.6833, size: 1.6551}
  mesh: meshes/wall_07.obj
- x: 38.2007
  thickness: 0.3
  appearance: {shade: 0.8326, texture_seed: 197954089}
  passage: {shape: cube, y: 1.2499, z: 2.5317, size: 2.1755}
  mesh: meshes/wall_08.obj
- x: 43.7796
  thickness: 0.3
  appearance: {shade: 0.1172, texture_seed: 2040571359}
  passage: {shape: cube, y: -0.8198, z: 2.3077, size: 1.67}
  mesh: meshes/wall_09.obj
