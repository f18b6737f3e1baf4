format_version: 1
name: level_100
seed: 5000
corridor: {length: 23.6608, width: 6.0, height: 4.0, shade: 0.6255}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 21.6608
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8197, texture_seed: 1206686810}
  passage: {shape: sphere, y: 0.1086, z: 1.4317, size: 2.1498}
  mesh: meshes/wall_00.obj
- x: 8.222
  thickness: 0.3
  appearance: {shade: 0.2641, texture_seed: 1307190570}
  passage: {shape: cube, y: -1.2749, z: 1.8217, size: 1.9258}
  mesh: meshes/wall_01.obj
- x: 11.6841
  thickness: 0.3
  appearance: {shade: 0.634, texture_seed: 1595518395}
  passage: {shape: sphere, y: -0.952, z: 2.7564, size: 1.8529}
  mesh: meshes/wall_02.obj
- x: 16.8053
  thickness: 0.3
  appearance: {shade: 0.1325, texture_seed: 889424171}
  passage: {shape: cube, y: 1.4715, z: 1.9814, size: 2.2587}
  mesh: meshes/wall_03.obj
- x: 21.1108
  thickness: 0.3
  appearance: {shade: 0.8736, texture_seed: 733184291}
  passage: {shape: sphere, y: 0.2452, z: 1.3357, size: 2.2111}
  mesh: meshes/wall_04.obj
