format_version: 1
name: level_191
seed: 5000
corridor: {length: 42.4458, width: 6.0, height: 4.0, shade: 0.6355}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 40.4458
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0801, texture_seed: 1723257727}
  passage: {shape: sphere, y: 0.1107, z: 2.6139, size: 1.8593}
  mesh: meshes/wall_00.obj
- x: 8.7528
  thickness: 0.3
  appearance: {shade: 0.76, texture_seed: 189432435}
  passage: {shape: cube, y: -1.2695, z: 1.3135, size: 1.7374}
  mesh: meshes/wall_01.obj
- x: 13.7874
  thickness: 0.3
  appearance: {shade: 0.2226, texture_seed: 339091176}
  passage: {shape: cube, y: 0.327, z: 1.4587, size: 1.9403}
  mesh: meshes/wall_02.obj
- x: 19.5432
  thickness: 0.3
  appearance: {shade: 0.7438, texture_seed: 1844142790}
  passage: {shape: cube, y: 1.2857, z: 2.4789, size: 1.4864}
  mesh: meshes/wall_03.obj
- x: 23.3405
  thickness: 0.3
  appearance: {shade: 0.1113, texture_seed: 17393794}
  passage: {shape: sphere, y: 1.112, z: 1.7899, size: 2.3035}
  mesh: meshes/wall_04.obj
- x: 27.901
  thickness: 0.3
  appearance: {shade: 0.6106, texture_seed: 1360391777}
  passage: {shape: sphere, y: 0.0032, z: 2.1338, size: 2.3944}
  mesh: meshes/wall_05.obj
- x: 31.4745
  thickness: 0.3
  appearance: {shade: 0.2243, texture_seed: 716204578}
  passage: {shape: sphere, y: 1.0695, z: 1.9117, size: 1.6295}
  mesh: meshes/wall_06.obj
- x: 35.2983
  thickness: 0.3
  appearance: {shade: 0.6262, texture_seed: 1710872589}
  passage: {shape: sphere, y: 0.8963, z: 1.6173, size: 1.1924}
  mesh: meshes/wall_07.obj
- x: 39.8958
  thickness: 0.3
  appearance: {shade: 0.3069, texture_seed: 866467377}
  passage: {shape: cube, y: -0.5107, z: 1.6958, size: 2.2397}
  mesh: meshes/wall_08.obj
