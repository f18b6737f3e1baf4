format_version: 1
name: level_181
seed: 5000
corridor: {length: 60.0068, width: 6.0, height: 4.0, shade: 0.6725}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 58.0068
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.584, texture_seed: 742766924}
  passage: {shape: cube, y: -0.211, z: 1.3709, size: 1.4825}
  mesh: meshes/wall_00.obj
- x: 9.4542
  thickness: 0.3
  appearance: {shade: 0.332, texture_seed: 1292192715}
  passage: {shape: cube, y: -1.471, z: 2.1119, size: 2.2134}
  mesh: meshes/wall_01.obj
- x: 14.0984
  thickness: 0.3
  appearance: {shade: 0.7258, texture_seed: 879455514}
  passage: {shape: sphere, y: -0.1862, z: 1.3353, size: 1.1366}
  mesh: meshes/wall_02.obj
- x: 18.777
  thickness: 0.3
  appearance: {shade: 0.2359, texture_seed: 2074756038}
  passage: {shape: sphere, y: 1.1966, z: 2.3191, size: 1.6052}
  mesh: meshes/wall_03.obj
- x: 23.0011
  thickness: 0.3
  appearance: {shade: 0.8367, texture_seed: 1469898484}
  passage: {shape: cube, y: 0.0724, z: 1.4886, size: 2.3729}
  mesh: meshes/wall_04.obj
- x: 27.5105
  thickness: 0.3
  appearance: {shade: 0.2212, texture_seed: 616559917}
  passage: {shape: cube, y: 1.2055, z: 1.3845, size: 2.0165}
  mesh: meshes/wall_05.obj
- x: 33.1217
  thickness: 0.3
  appearance: {shade: 0.8069, texture_seed: 660189034}
  passage: {shape: sphere, y: -0.2929, z: 1.8017, size: 1.9914}
  mesh: meshes/wall_06.obj
- x: 36.7053
  thickness: 0.3
  appearance: {shade: 0.1051, texture_seed: 855315762}
  passage: {shape: cube, y: 0.7407, z: 1.2196, size: 1.7645}
  mesh: meshes/wall_07.obj
- x: 41.5406
  thickness: 0.3
  appearance: {shade: 0.6821, texture_seed: 2145131954}
  passage: {shape: cube, y: -0.0274, z: 2.5331, size: 2.3689}
  mesh: meshes/wall_08.obj
- x: 47.2115
  thickness: 0.3
  appearance: {shade: 0.2825, texture_seed: 837357027}
  passage: {shape: cube, y: 0.8698, z: 2.4965, size: 2.3336}
  mesh: meshes/wall_09.obj
- x: 53.1612
  thickness: 0.3
  appearance: {shade: 0.7244, texture_seed: 2008442561}
  passage: {shape: cube, y: 0.1792, z: 2.1842, size: 2.073}
  mesh: meshes/wall_10.obj
- x: 57.4568
  thickness: 0.3
  appearance: {shade: 0.1627, texture_seed: 1987312981}
  passage: {shape: sphere, y: -0.5063, z: 2.7853, size: 1.1584}
  mesh: meshes/wall_11.obj
