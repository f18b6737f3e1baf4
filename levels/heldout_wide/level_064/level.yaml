format_version: 1
name: level_064
seed: 5000
corridor: {length: 22.4139, width: 6.0, height: 4.0, shade: 0.4239}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.4139
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1885, texture_seed: 834670021}
  passage: {shape: cube, y: 0.2501, z: 2.5297, size: 2.288}
  mesh: meshes/wall_00.obj
- x: 6.753
  thickness: 0.3
  appearance: {shade: 0.7386, texture_seed: 839363296}
  passage: {shape: cube, y: -1.4452, z: 1.6194, size: 1.8325}
  mesh: meshes/wall_01.obj
- x: 12.5756
  thickness: 0.3
  appearance: {shade: 0.1383, texture_seed: 209146919}
  passage: {shape: cube, y: 0.0835, z: 1.8564, size: 1.2311}
  mesh: meshes/wall_02.obj
- x: 16.5323
  thickness: 0.3
  appearance: {shade: 0.8671, texture_seed: 343091423}
  passage: {shape: sphere, y: 0.4533, z: 1.7454, size: 1.4237}
  mesh: meshes/wall_03.obj
- x: 19.8639
  thickness: 0.3
  appearance: {shade: 0.3578, texture_seed: 426866515}
  passage: {shape: sphere, y: 1.2785, z: 1.4677, size: 1.2749}
  mesh: meshes/wall_04.obj
