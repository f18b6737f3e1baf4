format_version: 1
name: level_000
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2213, texture_seed: 972233924}
  passage: {shape: cube, y: 0.4693, z: 1.2433, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6343, texture_seed: 1389783718}
  passage: {shape: cube, y: 0.1841, z: 1.6514, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1205, texture_seed: 1885044316}
  passage: {shape: cube, y: -0.4312, z: 2.1289, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7333, texture_seed: 788657138}
  passage: {shape: cube, y: -1.2332, z: 2.4732, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2111, texture_seed: 912252074}
  passage: {shape: cube, y: -0.4801, z: 2.3166, size: 2.0}
  mesh: meshes/wall_04.obj
