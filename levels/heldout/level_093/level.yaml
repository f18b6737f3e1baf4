format_version: 1
name: level_093
seed: 4000
corridor: {length: 35.0897, width: 6.0, height: 4.0, shade: 0.5243}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.0897
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3594, texture_seed: 229228235}
  passage: {shape: sphere, y: 1.3683, z: 2.6931, size: 2.1261}
  mesh: meshes/wall_00.obj
- x: 8.1541
  thickness: 0.3
  appearance: {shade: 0.7743, texture_seed: 2084159490}
  passage: {shape: sphere, y: 0.696, z: 2.3751, size: 1.7404}
  mesh: meshes/wall_01.obj
- x: 11.4169
  thickness: 0.3
  appearance: {shade: 0.335, texture_seed: 882682126}
  passage: {shape: sphere, y: 0.1526, z: 2.1733, size: 1.9809}
  mesh: meshes/wall_02.obj
- x: 14.6001
  thickness: 0.3
  appearance: {shade: 0.7527, texture_seed: 22260359}
  passage: {shape: sphere, y: -0.6402, z: 1.4382, size: 1.8427}
  mesh: meshes/wall_03.obj
- x: 18.8814
  thickness: 0.3
  appearance: {shade: 0.3584, texture_seed: 1659103789}
  passage: {shape: cube, y: 0.3431, z: 2.1328, size: 1.704}
  mesh: meshes/wall_04.obj
- x: 23.5844
  thickness: 0.3
  appearance: {shade: 0.7135, texture_seed: 2110016149}
  passage: {shape: cube, y: -0.0413, z: 1.7658, size: 2.1153}
  mesh: meshes/wall_05.obj
- x: 27.8079
  thickness: 0.3
  appearance: {shade: 0.2189, texture_seed: 857815856}
  passage: {shape: sphere, y: -1.05, z: 2.5291, size: 1.8533}
  mesh: meshes/wall_06.obj
- x: 32.5397
  thickness: 0.3
  appearance: {shade: 0.688, texture_seed: 93975013}
  passage: {shape: sphere, y: -0.3441, z: 2.5439, size: 1.6814}
  mesh: meshes/wall_07.obj
