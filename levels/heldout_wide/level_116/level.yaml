format_version: 1
name: level_116
seed: 5000
corridor: {length: 48.7271, width: 6.0, height: 4.0, shade: 0.6824}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 46.7271
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8585, texture_seed: 2271836}
  passage: {shape: sphere, y: -1.2671, z: 2.0437, size: 1.964}
  mesh: meshes/wall_00.obj
- x: 8.1173
  thickness: 0.3
  appearance: {shade: 0.1794, texture_seed: 2060563454}
  passage: {shape: cube, y: -0.6494, z: 2.1067, size: 1.6689}
  mesh: meshes/wall_01.obj
- x: 11.9097
  thickness: 0.3
  appearance: {shade: 0.6276, texture_seed: 756149618}
  passage: {shape: cube, y: 0.3188, z: 2.3803, size: 1.2868}
  mesh: meshes/wall_02.obj
- x: 16.1433
  thickness: 0.3
  appearance: {shade: 0.1948, texture_seed: 1517375180}
  passage: {shape: cube, y: -0.0689, z: 2.0211, size: 2.1001}
  mesh: meshes/wall_03.obj
- x: 21.8204
  thickness: 0.3
  appearance: {shade: 0.598, texture_seed: 1287346728}
  passage: {shape: cube, y: 0.8475, z: 2.1964, size: 2.1406}
  mesh: meshes/wall_04.obj
- x: 25.4136
  thickness: 0.3
  appearance: {shade: 0.2785, texture_seed: 80626491}
  passage: {shape: sphere, y: -0.7438, z: 2.7151, size: 2.078}
  mesh: meshes/wall_05.obj
- x: 31.1494
  thickness: 0.3
  appearance: {shade: 0.7521, texture_seed: 1900474093}
  passage: {shape: cube, y: 0.7994, z: 1.4715, size: 2.3142}
  mesh: meshes/wall_06.obj
- x: 35.5315
  thickness: 0.3
  appearance: {shade: 0.1482, texture_seed: 1623096816}
  passage: {shape: cube, y: 0.9862, z: 1.7628, size: 1.4741}
  mesh: meshes/wall_07.obj
- x: 41.5241
  thickness: 0.3
  appearance: {shade: 0.71, texture_seed: 1390387395}
  passage: {shape: sphere, y: -0.8726, z: 2.1091, size: 2.1131}
  mesh: meshes/wall_08.obj
- x: 46.1771
  thickness: 0.3
  appearance: {shade: 0.1395, texture_seed: 2531304}
  passage: {shape: sphere, y: 0.2927, z: 2.5621, size: 1.0673}
  mesh: meshes/wall_09.obj
