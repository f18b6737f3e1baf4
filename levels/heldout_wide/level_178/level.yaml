format_version: 1
name: level_178
seed: 5000
corridor: {length: 62.7877, width: 6.0, height: 4.0, shade: 0.6457}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 60.7877
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1463, texture_seed: 1502107642}
  passage: {shape: cube, y: -0.4787, z: 2.5738, size: 1.5542}
  mesh: meshes/wall_00.obj
- x: 8.5777
  thickness: 0.3
  appearance: {shade: 0.8502, texture_seed: 1921862909}
  passage: {shape: sphere, y: 1.2608, z: 1.9181, size: 1.738}
  mesh: meshes/wall_01.obj
- x: 13.4425
  thickness: 0.3
  appearance: {shade: 0.0909, texture_seed: 1092951053}
  passage: {shape: cube, y: -0.5267, z: 2.7293, size: 1.772}
  mesh: meshes/wall_02.obj
- x: 17.7003
  thickness: 0.3
  appearance: {shade: 0.8639, texture_seed: 218223614}
  passage: {shape: sphere, y: 1.4837, z: 1.7928, size: 2.2405}
  mesh: meshes/wall_03.obj
- x: 21.329
  thickness: 0.3
  appearance: {shade: 0.1278, texture_seed: 491000918}
  passage: {shape: sphere, y: 0.8377, z: 1.5629, size: 1.771}
  mesh: meshes/wall_04.obj
- x: 26.7723
  thickness: 0.3
  appearance: {shade: 0.6867, texture_seed: 1441939112}
  passage: {shape: cube, y: -0.561, z: 1.9544, size: 1.6003}
  mesh: meshes/wall_05.obj
- x: 32.3784
  thickness: 0.3
  appearance: {shade: 0.1416, texture_seed: 898076007}
  passage: {shape: cube, y: -0.5933, z: 2.3632, size: 2.3471}
  mesh: meshes/wall_06.obj
- x: 37.35
  thickness: 0.3
  appearance: {shade: 0.8762, texture_seed: 2132438139}
  passage: {shape: sphere, y: -1.4747, z: 2.1177, size: 1.6361}
  mesh: meshes/wall_07.obj
- x: 41.8055
  thickness: 0.3
  appearance: {shade: 0.1005, texture_seed: 195320471}
  passage: {shape: cube, y: -0.9581, z: 2.2309, size: 1.2897}
  mesh: meshes/wall_08.obj
- x: 46.4214
  thickness: 0.3
  appearance: {shade: 0.6075, texture_seed: 643461055}
  passage: {shape: sphere, y: -0.2745, z: 1.4349, size: 2.1096}
  mesh: meshes/wall_09.obj
- x: 51.3288
  thickness: 0.3
  appearance: {shade: 0.0883, texture_seed: 118970907}
  passage: {shape: sphere, y: -1.3959, z: 2.0816, size: 1.9035}
  mesh: meshes/wall_10.obj
- x: 56.1536
  thickness: 0.3
  appearance: {shade: 0.8429, texture_seed: 212332899}
  passage: {shape: sphere, y: 1.017, z: 1.7162, size: 2.1996}
  mesh: meshes/wall_11.obj
- x: 60.2377
  thickness: 0.3
  appearance: {shade: 0.0829, texture_seed: 1449211050}
  passage: {shape: sphere, y: 0.1111, z: 1.7302, size: 2.2245}
  mesh: meshes/wall_12.obj
