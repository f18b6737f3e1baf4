format_version: 1
name: level_132
seed: 5000
corridor: {length: 65.3413, width: 6.0, height: 4.0, shade: 0.616}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.3413
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1566, texture_seed: 965750787}
  passage: {shape: sphere, y: -0.9134, z: 2.1416, size: 1.7047}
  mesh: meshes/wall_00.obj
- x: 7.0568
  thickness: 0.3
  appearance: {shade: 0.8366, texture_seed: 702322249}
  passage: {shape: cube, y: -1.3835, z: 1.9971, size: 1.2606}
  mesh: meshes/wall_01.obj
- x: 12.6615
  thickness: 0.3
  appearance: {shade: 0.0956, texture_seed: 558581333}
  passage: {shape: cube, y: -0.2794, z: 1.6652, size: 2.2558}
  mesh: meshes/wall_02.obj
- x: 16.5535
  thickness: 0.3
  appearance: {shade: 0.7006, texture_seed: 986496058}
  passage: {shape: sphere, y: 1.3337, z: 1.7145, size: 1.2476}
  mesh: meshes/wall_03.obj
- x: 21.2607
  thickness: 0.3
  appearance: {shade: 0.3531, texture_seed: 1277823149}
  passage: {shape: cube, y: -1.401, z: 1.234, size: 1.4937}
  mesh: meshes/wall_04.obj
- x: 27.1402
  thickness: 0.3
  appearance: {shade: 0.6764, texture_seed: 1116545514}
  passage: {shape: sphere, y: -0.5313, z: 2.2529, size: 2.2144}
  mesh: meshes/wall_05.obj
- x: 30.1768
  thickness: 0.3
  appearance: {shade: 0.349, texture_seed: 1970794200}
  passage: {shape: cube, y: -0.7859, z: 2.0968, size: 1.4906}
  mesh: meshes/wall_06.obj
- x: 34.1145
  thickness: 0.3
  appearance: {shade: 0.7871, texture_seed: 238349406}
  passage: {shape: cube, y: 1.186, z: 1.4427, size: 2.2617}
  mesh: meshes/wall_07.obj
- x: 38.9356
  thickness: 0.3
  appearance: {shade: 0.1205, texture_seed: 76872364}
  passage: {shape: sphere, y: -0.6569, z: 2.4441, size: 2.2617}
  mesh: meshes/wall_08.obj
- x: 44.1224
  thickness: 0.3
  appearance: {shade: 0.818, texture_seed: 1343984617}
  passage: {shape: cube, y: 0.805, z: 1.3091, size: 1.4024}
  mesh: meshes/wall_09.obj
- x: 48.7067
  thickness: 0.3
  appearance: {shade: 0.2067, texture_seed: 1133373465}
  passage: {shape: cube, y: -1.2616, z: 1.3859, size: 2.1056}
  mesh: meshes/wall_10.obj
- x: 52.4571
  thickness: 0.3
  appearance: {shade: 0.6389, texture_seed: 1102461592}
  passage: {shape: sphere, y: 0.3408, z: 2.7503, size: 1.1506}
  mesh: meshes/wall_11.obj
- x: 58.402
  thickness: 0.3
  appearance: {shade: 0.0885, texture_seed: 1760630069}
  passage: {shape: sphere, y: -1.1278, z: 2.2531, size: 1.6604}
  mesh: meshes/wall_12.obj
- x: 62.7913
  thickness: 0.3
  appearance: {shade: 0.8682, texture_seed: 1008908127}
  passage: {shape: cube, y: 0.4888, z: 1.9956, size: 2.3409}
  mesh: meshes/wall_13.obj
