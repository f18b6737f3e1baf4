format_version: 1
name: level_008
seed: 5000
corridor: {length: 55.0367, width: 6.0, height: 4.0, shade: 0.4086}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 53.0367
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7033, texture_seed: 233052038}
  passage: {shape: cube, y: 1.1957, z: 2.5701, size: 1.3188}
  mesh: meshes/wall_00.obj
- x: 7.2694
  thickness: 0.3
  appearance: {shade: 0.2808, texture_seed: 1460262845}
  passage: {shape: cube, y: -0.3555, z: 2.1341, size: 1.8494}
  mesh: meshes/wall_01.obj
- x: 12.8518
  thickness: 0.3
  appearance: {shade: 0.8235, texture_seed: 390794625}
  passage: {shape: cube, y: 1.1384, z: 2.1724, size: 1.4307}
  mesh: meshes/wall_02.obj
- x: 17.1099
  thickness: 0.3
  appearance: {shade: 0.2226, texture_seed: 642762321}
  passage: {shape: cube, y: -0.5202, z: 2.6086, size: 1.7502}
  mesh: meshes/wall_03.obj
- x: 22.1406
  thickness: 0.3
  appearance: {shade: 0.7474, texture_seed: 671631841}
  passage: {shape: sphere, y: 0.6527, z: 2.0519, size: 2.2814}
  mesh: meshes/wall_04.obj
- x: 27.414
  thickness: 0.3
  appearance: {shade: 0.3134, texture_seed: 755968809}
  passage: {shape: cube, y: -1.2628, z: 1.5332, size: 1.8943}
  mesh: meshes/wall_05.obj
- x: 30.5065
  thickness: 0.3
  appearance: {shade: 0.8865, texture_seed: 1254386972}
  passage: {shape: sphere, y: 1.2239, z: 1.8396, size: 2.1619}
  mesh: meshes/wall_06.obj
- x: 34.2239
  thickness: 0.3
  appearance: {shade: 0.2106, texture_seed: 1300732641}
  passage: {shape: sphere, y: 0.0045, z: 2.4359, size: 1.351}
  mesh: meshes/wall_07.obj
- x: 37.6669
  thickness: 0.3
  appearance: {shade: 0.7349, texture_seed: 1060331346}
  passage: {shape: sphere, y: 1.4691, z: 2.3638, size: 2.1322}
  mesh: meshes/wall_08.obj
- x: 41.6702
  thickness: 0.3
  appearance: {shade: 0.2849, texture_seed: 1519749789}
  passage: {shape: sphere, y: 0.5673, z: 2.5004, size: 1.4345}
  mesh: meshes/wall_09.obj
- x: 44.7258
  thickness: 0.3
  appearance: {shade: 0.6607, texture_seed: 1990318381}
  passage: {shape: cube, y: 0.9963, z: 1.897, size: 1.4757}
  mesh: meshes/wall_10.obj
- x: 49.0559
  thickness: 0.3
  appearance: {shade: 0.2951, texture_seed: 244380835}
  passage: {shape: sphere, y: 1.0565, z: 2.6522, size: 2.1653}
  mesh: meshes/wall_11.obj
- x: 52.4867
  thickness: 0.3
  appearance: {shade: 0.852, texture_seed: 25013408}
  passage: {shape: cube, y: -0.3599, z: 2.368, size: 2.3442}
  mesh: meshes/wall_12.obj
