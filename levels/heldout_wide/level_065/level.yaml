format_version: 1
name: level_065
seed: 5000
corridor: {length: 53.7553, width: 6.0, height: 4.0, shade: 0.5261}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 51.7553
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8334, texture_seed: 842908507}
  passage: {shape: sphere, y: -0.9038, z: 1.9529, size: 1.7393}
  mesh: meshes/wall_00.obj
- x: 8.4959
  thickness: 0.3
  appearance: {shade: 0.1279, texture_seed: 1192143038}
  passage: {shape: sphere, y: 0.0623, z: 1.861, size: 1.4654}
  mesh: meshes/wall_01.obj
- x: 14.071
  thickness: 0.3
  appearance: {shade: 0.7835, texture_seed: 1708758445}
  passage: {shape: cube, y: 1.1186, z: 1.8284, size: 1.2614}
  mesh: meshes/wall_02.obj
- x: 19.646
  thickness: 0.3
  appearance: {shade: 0.0923, texture_seed: 1024337354}
  passage: {shape: cube, y: 1.3498, z: 2.6912, size: 2.053}
  mesh: meshes/wall_03.obj
- x: 24.2265
  thickness: 0.3
  appearance: {shade: 0.8432, texture_seed: 2099549335}
  passage: {shape: cube, y: 0.0918, z: 1.8965, size: 1.3111}
  mesh: meshes/wall_04.obj
- x: 28.5246
  thickness: 0.3
  appearance: {shade: 0.1875, texture_seed: 2041992362}
  passage: {shape: sphere, y: -1.37, z: 1.9985, size: 2.2293}
  mesh: meshes/wall_05.obj
- x: 32.4188
  thickness: 0.3
  appearance: {shade: 0.5964, texture_seed: 201870938}
  passage: {shape: sphere, y: -1.2595, z: 1.2909, size: 2.0087}
  mesh: meshes/wall_06.obj
- x: 35.9104
  thickness: 0.3
  appearance: {shade: 0.2533, texture_seed: 922843992}
  passage: {shape: cube, y: 0.0542, z: 2.3264, size: 2.2854}
  mesh: meshes/wall_07.obj
- x: 39.324
  thickness: 0.3
  appearance: {shade: 0.7669, texture_seed: 306581747}
  passage: {shape: sphere, y: -0.0584, z: 2.5809, size: 1.7142}
  mesh: meshes/wall_08.obj
- x: 43.835
  thickness: 0.3
  appearance: {shade: 0.2581, texture_seed: 885661688}
  passage: {shape: sphere, y: -0.5128, z: 2.3931, size: 1.6433}
  mesh: meshes/wall_09.obj
- x: 47.99
  thickness: 0.3
  appearance: {shade: 0.8947, texture_seed: 491156786}
  passage: {shape: cube, y: -1.2633, z: 1.9607, size: 1.0869}
  mesh: meshes/wall_10.obj
- x: 51.2053
  thickness: 0.3
  appearance: {shade: 0.2204, texture_seed: 1372784562}
  passage: {shape: cube, y: 0.008, z: 2.1766, size: 1.2668}
  mesh: meshes/wall_11.obj
