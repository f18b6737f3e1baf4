format_version: 1
name: level_106
seed: 5000
corridor: {length: 58.5009, width: 6.0, height: 4.0, shade: 0.4745}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 56.5009
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7178, texture_seed: 320410000}
  passage: {shape: cube, y: 0.3129, z: 1.4955, size: 2.1739}
  mesh: meshes/wall_00.obj
- x: 9.0754
  thickness: 0.3
  appearance: {shade: 0.321, texture_seed: 913064280}
  passage: {shape: cube, y: -1.0247, z: 1.934, size: 2.2044}
  mesh: meshes/wall_01.obj
- x: 13.9024
  thickness: 0.3
  appearance: {shade: 0.7751, texture_seed: 1055557631}
  passage: {shape: cube, y: 0.8329, z: 1.529, size: 1.3385}
  mesh: meshes/wall_02.obj
- x: 17.516
  thickness: 0.3
  appearance: {shade: 0.1814, texture_seed: 932201015}
  passage: {shape: cube, y: 0.0795, z: 2.7309, size: 1.4209}
  mesh: meshes/wall_03.obj
- x: 21.7673
  thickness: 0.3
  appearance: {shade: 0.8711, texture_seed: 1142107995}
  passage: {shape: cube, y: -0.421, z: 2.6337, size: 2.2178}
  mesh: meshes/wall_04.obj
- x: 26.7332
  thickness: 0.3
  appearance: {shade: 0.3418, texture_seed: 552779591}
  passage: {shape: cube, y: -1.0033, z: 1.4171, size: 1.7604}
  mesh: meshes/wall_05.obj
- x: 30.2447
  thickness: 0.3
  appearance: {shade: 0.6963, texture_seed: 24212865}
  passage: {shape: sphere, y: 1.1823, z: 1.9879, size: 1.6816}
  mesh: meshes/wall_06.obj
- x: 35.3962
  thickness: 0.3
  appearance: {shade: 0.1204, texture_seed: 603259734}
  passage: {shape: cube, y: -1.1229, z: 2.574, size: 1.6647}
  mesh: meshes/wall_07.obj
- x: 40.1517
  thickness: 0.3
  appearance: {shade: 0.8264, texture_seed: 1753593630}
  passage: {shape: sphere, y: 1.0457, z: 2.1545, size: 1.6935}
  mesh: meshes/wall_08.obj
- x: 46.0491
  thickness: 0.3
  appearance: {shade: 0.1505, texture_seed: 1861306210}
  passage: {shape: sphere, y: -0.3191, z: 1.7556, size: 1.9377}
  mesh: meshes/wall_09.obj
- x: 49.6769
  thickness: 0.3
  appearance: {shade: 0.6678, texture_seed: 949312884}
  passage: {shape: cube, y: 0.1324, z: 1.2787, size: 1.9648}
  mesh: meshes/wall_10.obj
- x: 52.7828
  thickness: 0.3
  appearance: {shade: 0.3274, texture_seed: 940934510}
  passage: {shape: sphere, y: 1.3667, z: 1.7203, size: 1.1461}
  mesh: meshes/wall_11.obj
- x: 55.9509
  thickness: 0.3
  appearance: {shade: 0.8017, texture_seed: 590849252}
  passage: {shape: cube, y: -1.2515, z: 2.3695, size: 1.7317}
  mesh: meshes/wall_12.obj
