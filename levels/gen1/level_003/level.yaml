format_version: 1
name: level_003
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
  appearance: {shade: 0.2357, texture_seed: 444828474}
  passage: {shape: cube, y: 0.6717, z: 1.3223, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7444, texture_seed: 2132706318}
  passage: {shape: cube, y: -0.0618, z: 2.0035, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2244, texture_seed: 19906960}
  passage: {shape: cube, y: 1.0463, z: 1.4808, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.752, texture_seed: 2111521780}
  passage: {shape: cube, y: 0.5935, z: 1.7961, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.136, texture_seed: 806046246}
  passage: {shape: cube, y: 0.7295, z: 2.0933, size: 2.0}
  mesh: meshes/wall_04.obj
