format_version: 1
name: level_153
seed: 5000
corridor: {length: 41.5522, width: 6.0, height: 4.0, shade: 0.4993}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 39.5522
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3127, texture_seed: 1076411285}
  passage: {shape: cube, y: 0.7457, z: 1.3877, size: 1.9915}
  mesh: meshes/wall_00.obj
- x: 9.5293
  thickness: 0.3
  appearance: {shade: 0.5869, texture_seed: 594000532}
  passage: {shape: cube, y: -0.5603, z: 1.627, size: 1.6105}
  mesh: meshes/wall_01.obj
- x: 13.8678
  thickness: 0.3
  appearance: {shade: 0.3551, texture_seed: 931970147}
  passage: {shape: sphere, y: 0.4028, z: 1.7399, size: 1.3912}
  mesh: meshes/wall_02.obj
- x: 18.067
  thickness: 0.3
  appearance: {shade: 0.6635, texture_seed: 1605025415}
  passage: {shape: sphere, y: 0.7433, z: 2.0312, size: 1.2073}
  mesh: meshes/wall_03.obj
- x: 23.2547
  thickness: 0.3
  appearance: {shade: 0.3219, texture_seed: 341445465}
  passage: {shape: cube, y: -1.3702, z: 2.1402, size: 2.3962}
  mesh: meshes/wall_04.obj
- x: 26.7759
  thickness: 0.3
  appearance: {shade: 0.7792, texture_seed: 805531315}
  passage: {shape: sphere, y: 1.1489, z: 2.687, size: 1.3658}
  mesh: meshes/wall_05.obj
- x: 29.8576
  thickness: 0.3
  appearance: {shade: 0.1853, texture_seed: 222325604}
  passage: {shape: sphere, y: 1.2066, z: 2.2204, size: 1.4545}
  mesh: meshes/wall_06.obj
- x: 34.4162
  thickness: 0.3
  appearance: {shade: 0.6081, texture_seed: 674849414}
  passage: {shape: sphere, y: 0.8792, z: 1.8204, size: 1.5175}
  mesh: meshes/wall_07.obj
- x: 39.0022
  thickness: 0.3
  appearance: {shade: 0.0865, texture_seed: 1206706678}
  passage: {shape: sphere, y: 0.4333, z: 2.3366, size: 2.0246}
  mesh: meshes/wall_08.obj
