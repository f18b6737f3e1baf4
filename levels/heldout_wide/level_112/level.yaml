format_version: 1
name: level_112
seed: 5000
corridor: {length: 41.1266, width: 6.0, height: 4.0, shade: 0.6012}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 39.1266
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6854, texture_seed: 494942268}
  passage: {shape: cube, y: 0.1357, z: 2.523, size: 2.1223}
  mesh: meshes/wall_00.obj
- x: 7.3389
  thickness: 0.3
  appearance: {shade: 0.2343, texture_seed: 1257978175}
  passage: {shape: sphere, y: -1.2756, z: 2.5332, size: 1.8355}
  mesh: meshes/wall_01.obj
- x: 11.1269
  thickness: 0.3
  appearance: {shade: 0.7004, texture_seed: 1780548670}
  passage: {shape: sphere, y: 1.3365, z: 2.5443, size: 1.1797}
  mesh: meshes/wall_02.obj
- x: 16.6813
  thickness: 0.3
  appearance: {shade: 0.1305, texture_seed: 1959206114}
  passage: {shape: cube, y: -1.1173, z: 1.8698, size: 1.1182}
  mesh: meshes/wall_03.obj
- x: 19.7201
  thickness: 0.3
  appearance: {shade: 0.7641, texture_seed: 1387472642}
  passage: {shape: sphere, y: 1.2111, z: 2.7031, size: 1.6756}
  mesh: meshes/wall_04.obj
- x: 24.5867
  thickness: 0.3
  appearance: {shade: 0.0892, texture_seed: 750335826}
  passage: {shape: sphere, y: 0.2729, z: 1.6228, size: 1.9684}
  mesh: meshes/wall_05.obj
- x: 29.0519
  thickness: 0.3
  appearance: {shade: 0.8503, texture_seed: 1338169785}
  passage: {shape: sphere, y: -0.534, z: 2.5053, size: 2.3365}
  mesh: meshes/wall_06.obj
- x: 34.5313
  thickness: 0.3
  appearance: {shade: 0.2443, texture_seed: 114946134}
  passage: {shape: cube, y: -0.875, z: 1.9007, size: 1.8291}
  mesh: meshes/wall_07.obj
- x: 38.5766
  thickness: 0.3
  appearance: {shade: 0.8126, texture_seed: 103279152}
  passage: {shape: sphere, y: 0.6009, z: 2.0475, size: 2.1066}
  mesh: meshes/wall_08.obj
