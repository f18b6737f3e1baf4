format_version: 1
name: level_004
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
  appearance: {shade: 0.1307, texture_seed: 2033936565}
  passage: {shape: cube, y: 0.3564, z: 1.8807, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8298, texture_seed: 917324404}
  passage: {shape: cube, y: 0.0681, z: 2.6711, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2511, texture_seed: 895935597}
  passage: {shape: cube, y: 0.4092, z: 1.8856, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6866, texture_seed: 420045671}
  passage: {shape: cube, y: -0.1207, z: 1.3596, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1862, texture_seed: 469358838}
  passage: {shape: cube, y: -0.5615, z: 2.0251, size: 2.0}
  mesh: meshes/wall_04.obj
