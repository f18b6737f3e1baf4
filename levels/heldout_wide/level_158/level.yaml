format_version: 1
name: level_158
seed: 5000
corridor: {length: 34.7945, width: 6.0, height: 4.0, shade: 0.4226}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.7945
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1238, texture_seed: 435828484}
  passage: {shape: sphere, y: -0.1126, z: 1.5321, size: 1.6361}
  mesh: meshes/wall_00.obj
- x: 7.2489
  thickness: 0.3
  appearance: {shade: 0.7152, texture_seed: 932258228}
  passage: {shape: sphere, y: -1.1282, z: 1.4874, size: 1.9937}
  mesh: meshes/wall_01.obj
- x: 11.3759
  thickness: 0.3
  appearance: {shade: 0.1725, texture_seed: 187332980}
  passage: {shape: cube, y: -0.8857, z: 2.2311, size: 1.8904}
  mesh: meshes/wall_02.obj
- x: 17.0601
  thickness: 0.3
  appearance: {shade: 0.8815, texture_seed: 577577785}
  passage: {shape: cube, y: 1.2115, z: 1.9238, size: 1.4683}
  mesh: meshes/wall_03.obj
- x: 20.5765
  thickness: 0.3
  appearance: {shade: 0.329, texture_seed: 35046534}
  passage: {shape: cube, y: -0.8489, z: 1.3274, size: 1.8207}
  mesh: meshes/wall_04.obj
- x: 24.3761
  thickness: 0.3
  appearance: {shade: 0.8203, texture_seed: 1719547979}
  passage: {shape: sphere, y: 1.0384, z: 1.6245, size: 1.9145}
  mesh: meshes/wall_05.obj
- x: 29.2181
  thickness: 0.3
  appearance: {shade: 0.2087, texture_seed: 1025887969}
  passage: {shape: cube, y: 1.2038, z: 2.0704, size: 1.9903}
  mesh: meshes/wall_06.obj
- x: 32.2445
  thickness: 0.3
  appearance: {shade: 0.8492, texture_seed: 1722014431}
  passage: {shape: sphere, y: 1.4521, z: 1.8216, size: 1.3138}
  mesh: meshes/wall_07.obj
