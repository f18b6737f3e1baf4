format_version: 1
name: level_197
seed: 5000
corridor: {length: 69.0143, width: 6.0, height: 4.0, shade: 0.6845}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 67.0143
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2277, texture_seed: 35914465}
  passage: {shape: sphere, y: 0.2366, z: 1.4227, size: 2.28}
  mesh: meshes/wall_00.obj
- x: 8.8929
  thickness: 0.3
  appearance: {shade: 0.6364, texture_seed: 1596432278}
  passage: {shape: sphere, y: -1.2714, z: 2.2993, size: 1.1283}
  mesh: meshes/wall_01.obj
- x: 12.0851
  thickness: 0.3
  appearance: {shade: 0.2422, texture_seed: 1848130588}
  passage: {shape: sphere, y: 0.8316, z: 2.3968, size: 2.0581}
  mesh: meshes/wall_02.obj
- x: 15.265
  thickness: 0.3
  appearance: {shade: 0.7118, texture_seed: 780269570}
  passage: {shape: sphere, y: 0.4922, z: 1.4391, size: 1.4486}
  mesh: meshes/wall_03.obj
- x: 19.0102
  thickness: 0.3
  appearance: {shade: 0.2729, texture_seed: 1759006941}
  passage: {shape: cube, y: 1.4896, z: 2.7053, size: 1.0843}
  mesh: meshes/wall_04.obj
- x: 23.105
  thickness: 0.3
  appearance: {shade: 0.8626, texture_seed: 162511831}
  passage: {shape: sphere, y: -0.4505, z: 1.9543, size: 2.2412}
  mesh: meshes/wall_05.obj
- x: 29.0079
  thickness: 0.3
  appearance: {shade: 0.3335, texture_seed: 274144862}
  passage: {shape: sphere, y: -0.0799, z: 1.5238, size: 1.671}
  mesh: meshes/wall_06.obj
- x: 32.5377
  thickness: 0.3
  appearance: {shade: 0.6129, texture_seed: 536310511}
  passage: {shape: sphere, y: 1.157, z: 2.2452, size: 1.7242}
  mesh: meshes/wall_07.obj
- x: 38.1301
  thickness: 0.3
  appearance: {shade: 0.2492, texture_seed: 1042309556}
  passage: {shape: sphere, y: 0.1059, z: 1.536, size: 1.4546}
  mesh: meshes/wall_08.obj
- x: 42.753
  thickness: 0.3
  appearance: {shade: 0.7532, texture_seed: 28121793}
  passage: {shape: sphere, y: 0.355, z: 2.4024, size: 2.1516}
  mesh: meshes/wall_09.obj
- x: 46.7128
  thickness: 0.3
  appearance: {shade: 0.3512, texture_seed: 853054480}
  passage: {shape: cube, y: -0.464, z: 2.6638, size: 1.2034}
  mesh: meshes/wall_10.obj
- x: 52.4536
  thickness: 0.3
  appearance: {shade: 0.741, texture_seed: 1630311231}
  passage: {shape: sphere, y: -0.3238, z: 1.328, size: 1.1289}
  mesh: meshes/wall_11.obj
- x: 55.5868
  thickness: 0.3
  appearance: {shade: 0.184, texture_seed: 714889620}
  passage: {shape: sphere, y: 0.5014, z: 2.2382, size: 2.1901}
  mesh: meshes/wall_12.obj
- x: 61.4598
  thickness: 0.3
  appearance: {shade: 0.6549, texture_seed: 46050099}
  passage: {shape: sphere, y: 0.3339, z: 2.2851, size: 1.4956}
  mesh: meshes/wall_13.obj
- x: 66.4643
  thickness: 0.3
  appearance: {shade: 0.2569, texture_seed: 1926026250}
  passage: {shape: sphere, y: 1.0274, z: 1.3477, size: 1.4854}
  mesh: meshes/wall_14.obj
