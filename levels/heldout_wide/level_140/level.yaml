format_version: 1
name: level_140
seed: 5000
corridor: {length: 49.155, width: 6.0, height: 4.0, shade: 0.5545}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.155
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8397, texture_seed: 1391242934}
  passage: {shape: cube, y: 1.2591, z: 1.7284, size: 2.3103}
  mesh: meshes/wall_00.obj
- x: 9.292
  thickness: 0.3
  appearance: {shade: 0.2068, texture_seed: 511108830}
  passage: {shape: cube, y: 0.9848, z: 1.9805, size: 1.2412}
  mesh: meshes/wall_01.obj
- x: 12.4676
  thickness: 0.3
  appearance: {shade: 0.6079, texture_seed: 2028009586}
  passage: {shape: cube, y: 0.094, z: 2.5306, size: 1.1262}
  mesh: meshes/wall_02.obj
- x: 17.6157
  thickness: 0.3
  appearance: {shade: 0.2561, texture_seed: 1397260719}
  passage: {shape: sphere, y: -1.3906, z: 1.9423, size: 1.5845}
  mesh: meshes/wall_03.obj
- x: 21.8914
  thickness: 0.3
  appearance: {shade: 0.7336, texture_seed: 245729628}
  passage: {shape: sphere, y: 1.2665, z: 2.4565, size: 2.0478}
  mesh: meshes/wall_04.obj
- x: 26.2673
  thickness: 0.3
  appearance: {shade: 0.3383, texture_seed: 855412199}
  passage: {shape: sphere, y: 0.5211, z: 2.2129, size: 2.1147}
  mesh: meshes/wall_05.obj
- x: 31.5503
  thickness: 0.3
  appearance: {shade: 0.6939, texture_seed: 981369007}
  passage: {shape: cube, y: -0.5877, z: 2.6941, size: 1.8408}
  mesh: meshes/wall_06.obj
- x: 35.4653
  thickness: 0.3
  appearance: {shade: 0.1593, texture_seed: 195910200}
  passage: {shape: cube, y: 1.1989, z: 1.8891, size: 2.1685}
  mesh: meshes/wall_07.obj
- x: 38.6942
  thickness: 0.3
  appearance: {shade: 0.8509, texture_seed: 1067090409}
  passage: {shape: sphere, y: -0.1625, z: 2.0627, size: 2.0548}
  mesh: meshes/wall_08.obj
- x: 42.4986
  thickness: 0.3
  appearance: {shade: 0.2796, texture_seed: 1698603432}
  passage: {shape: sphere, y: -0.9345, z: 2.1971, size: 1.436}
  mesh: meshes/wall_09.obj
- x: 46.605
  thickness: 0.3
  appearance: {shade: 0.667, texture_seed: 309402419}
  passage: {shape: sphere, y: 0.6957, z: 2.042, size: 2.3255}
  mesh: meshes/wall_10.obj
