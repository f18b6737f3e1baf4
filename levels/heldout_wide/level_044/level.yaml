format_version: 1
name: level_044
seed: 5000
corridor: {length: 39.6833, width: 6.0, height: 4.0, shade: 0.5052}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 37.6833
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6961, texture_seed: 1582078822}
  passage: {shape: sphere, y: 1.1714, z: 2.1696, size: 1.4619}
  mesh: meshes/wall_00.obj
- x: 6.9408
  thickness: 0.3
  appearance: {shade: 0.1223, texture_seed: 57554152}
  passage: {shape: sphere, y: -1.4044, z: 2.4433, size: 2.241}
  mesh: meshes/wall_01.obj
- x: 10.5384
  thickness: 0.3
  appearance: {shade: 0.6501, texture_seed: 520165376}
  passage: {shape: sphere, y: -1.1366, z: 1.254, size: 1.9456}
  mesh: meshes/wall_02.obj
- x: 16.3926
  thickness: 0.3
  appearance: {shade: 0.1462, texture_seed: 1703428383}
  passage: {shape: cube, y: 1.2088, z: 2.1105, size: 1.4259}
  mesh: meshes/wall_03.obj
- x: 20.397
  thickness: 0.3
  appearance: {shade: 0.8251, texture_seed: 1020963853}
  passage: {shape: cube, y: 0.7138, z: 2.002, size: 1.2548}
  mesh: meshes/wall_04.obj
- x: 24.8074
  thickness: 0.3
  appearance: {shade: 0.1072, texture_seed: 138165477}
  passage: {shape: sphere, y: 1.3133, z: 2.4162, size: 2.2906}
  mesh: meshes/wall_05.obj
- x: 28.4163
  thickness: 0.3
  appearance: {shade: 0.6926, texture_seed: 1548907707}
  passage: {shape: sphere, y: 1.3699, z: 1.5116, size: 1.8366}
  mesh: meshes/wall_06.obj
- x: 31.5271
  thickness: 0.3
  appearance: {shade: 0.298, texture_seed: 696077455}
  passage: {shape: cube, y: 0.7588, z: 2.4469, size: 1.4665}
  mesh: meshes/wall_07.obj
- x: 37.1333
  thickness: 0.3
  appearance: {shade: 0.6325, texture_seed: 469916176}
  passage: {shape: sphere, y: 0.4081, z: 1.9625, size: 1.2507}
  mesh: meshes/wall_08.obj
