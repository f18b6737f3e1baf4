format_version: 1
name: level_068
seed: 4000
corridor: {length: 32.1745, width: 6.0, height: 4.0, shade: 0.5941}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.1745
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7819, texture_seed: 1358889945}
  passage: {shape: cube, y: 1.2848, z: 1.9212, size: 1.7911}
  mesh: meshes/wall_00.obj
- x: 7.7044
  thickness: 0.3
  appearance: {shade: 0.0859, texture_seed: 735682349}
  passage: {shape: sphere, y: 0.5094, z: 1.2352, size: 1.9976}
  mesh: meshes/wall_01.obj
- x: 10.8116
  thickness: 0.3
  appearance: {shade: 0.7901, texture_seed: 1571369766}
  passage: {shape: cube, y: 0.5703, z: 1.6359, size: 1.7915}
  mesh: meshes/wall_02.obj
- x: 13.8119
  thickness: 0.3
  appearance: {shade: 0.2258, texture_seed: 1352100624}
  passage: {shape: sphere, y: -0.3931, z: 1.4466, size: 2.3426}
  mesh: meshes/wall_03.obj
- x: 17.0597
  thickness: 0.3
  appearance: {shade: 0.6964, texture_seed: 2016377525}
  passage: {shape: sphere, y: 0.4501, z: 1.4869, size: 1.6148}
  mesh: meshes/wall_04.obj
- x: 21.3336
  thickness: 0.3
  appearance: {shade: 0.2372, texture_seed: 1196424311}
  passage: {shape: sphere, y: 1.0756, z: 1.6265, size: 1.6613}
  mesh: meshes/wall_05.obj
- x: 25.217
  thickness: 0.3
  appearance: {shade: 0.5939, texture_seed: 148072815}
  passage: {shape: sphere, y: 0.4034, z: 1.8639, size: 1.8463}
  mesh: meshes/wall_06.obj
- x: 29.6245
  thickness: 0.3
  appearance: {shade: 0.342, texture_seed: 878701190}
  passage: {shape: cube, y: 1.2378, z: 2.184, size: 1.9878}
  mesh: meshes/wall_07.obj
