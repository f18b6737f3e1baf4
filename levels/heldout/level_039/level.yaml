format_version: 1
name: level_039
seed: 4000
corridor: {length: 33.1977, width: 6.0, height: 4.0, shade: 0.4413}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.1977
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6503, texture_seed: 1913825024}
  passage: {shape: sphere, y: 0.2419, z: 2.3182, size: 2.3707}
  mesh: meshes/wall_00.obj
- x: 6.6019
  thickness: 0.3
  appearance: {shade: 0.2339, texture_seed: 1521095330}
  passage: {shape: cube, y: 0.41, z: 1.6349, size: 2.2554}
  mesh: meshes/wall_01.obj
- x: 11.5154
  thickness: 0.3
  appearance: {shade: 0.6147, texture_seed: 1346905605}
  passage: {shape: cube, y: -0.5173, z: 2.1331, size: 2.1523}
  mesh: meshes/wall_02.obj
- x: 15.2214
  thickness: 0.3
  appearance: {shade: 0.2714, texture_seed: 968601036}
  passage: {shape: sphere, y: 0.4777, z: 2.2353, size: 1.7632}
  mesh: meshes/wall_03.obj
- x: 19.368
  thickness: 0.3
  appearance: {shade: 0.7605, texture_seed: 413307735}
  passage: {shape: cube, y: 1.3288, z: 2.3413, size: 1.7686}
  mesh: meshes/wall_04.obj
- x: 22.9086
  thickness: 0.3
  appearance: {shade: 0.1218, texture_seed: 467706858}
  passage: {shape: cube, y: 0.7355, z: 2.5043, size: 2.1558}
  mesh: meshes/wall_05.obj
- x: 26.6497
  thickness: 0.3
  appearance: {shade: 0.5936, texture_seed: 2008030634}
  passage: {shape: cube, y: 1.0791, z: 2.3859, size: 2.145}
  mesh: meshes/wall_06.obj
- x: 30.6477
  thickness: 0.3
  appearance: {shade: 0.2478, texture_seed: 40416294}
  passage: {shape: cube, y: 0.4074, z: 1.6013, size: 1.8426}
  mesh: meshes/wall_07.obj
