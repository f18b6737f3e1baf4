format_version: 1
name: level_072
seed: 5000
corridor: {length: 62.4106, width: 6.0, height: 4.0, shade: 0.4777}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 60.4106
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2702, texture_seed: 178494787}
  passage: {shape: cube, y: 1.127, z: 1.9231, size: 1.2903}
  mesh: meshes/wall_00.obj
- x: 8.8842
  thickness: 0.3
  appearance: {shade: 0.8028, texture_seed: 1937359436}
  passage: {shape: sphere, y: -0.0008, z: 2.6486, size: 1.7732}
  mesh: meshes/wall_01.obj
- x: 12.381
  thickness: 0.3
  appearance: {shade: 0.1035, texture_seed: 1289229255}
  passage: {shape: cube, y: 0.4606, z: 2.2064, size: 1.7584}
  mesh: meshes/wall_02.obj
- x: 16.794
  thickness: 0.3
  appearance: {shade: 0.6046, texture_seed: 2083891048}
  passage: {shape: sphere, y: 0.0967, z: 2.7832, size: 1.9771}
  mesh: meshes/wall_03.obj
- x: 22.6243
  thickness: 0.3
  appearance: {shade: 0.246, texture_seed: 1477052173}
  passage: {shape: cube, y: 1.2945, z: 1.9333, size: 2.0188}
  mesh: meshes/wall_04.obj
- x: 26.1036
  thickness: 0.3
  appearance: {shade: 0.8161, texture_seed: 193038233}
  passage: {shape: sphere, y: 1.4995, z: 2.5364, size: 1.7536}
  mesh: meshes/wall_05.obj
- x: 31.029
  thickness: 0.3
  appearance: {shade: 0.2611, texture_seed: 634817273}
  passage: {shape: cube, y: 0.1266, z: 1.7208, size: 1.7}
  mesh: meshes/wall_06.obj
- x: 34.2829
  thickness: 0.3
  appearance: {shade: 0.6929, texture_seed: 1864217938}
  passage: {shape: cube, y: 1.0582, z: 1.6843, size: 1.4714}
  mesh: meshes/wall_07.obj
- x: 39.667
  thickness: 0.3
  appearance: {shade: 0.1019, texture_seed: 576244795}
  passage: {shape: sphere, y: -0.7575, z: 1.8606, size: 2.0121}
  mesh: meshes/wall_08.obj
- x: 42.9804
  thickness: 0.3
  appearance: {shade: 0.6795, texture_seed: 1271560958}
  passage: {shape: sphere, y: 0.7111, z: 1.5867, size: 1.0856}
  mesh: meshes/wall_09.obj
- x: 48.7316
  thickness: 0.3
  appearance: {shade: 0.2403, texture_seed: 251820685}
  passage: {shape: cube, y: -0.9537, z: 1.2768, size: 1.6883}
  mesh: meshes/wall_10.obj
- x: 54.6117
  thickness: 0.3
  appearance: {shade: 0.6448, texture_seed: 625358601}
  passage: {shape: cube, y: 0.7545, z: 2.5327, size: 1.4799}
  mesh: meshes/wall_11.obj
- x: 59.8606
  thickness: 0.3
  appearance: {shade: 0.2215, texture_seed: 1946076101}
  passage: {shape: cube, y: 1.3634, z: 2.6686, size: 1.8993}
  mesh: meshes/wall_12.obj
