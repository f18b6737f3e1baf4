format_version: 1
name: level_035
seed: 4000
corridor: {length: 34.6529, width: 6.0, height: 4.0, shade: 0.5697}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.6529
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2249, texture_seed: 332131564}
  passage: {shape: cube, y: -1.0099, z: 2.4969, size: 2.2902}
  mesh: meshes/wall_00.obj
- x: 7.5621
  thickness: 0.3
  appearance: {shade: 0.8455, texture_seed: 1344540308}
  passage: {shape: cube, y: -0.6923, z: 2.3933, size: 2.0524}
  mesh: meshes/wall_01.obj
- x: 11.1772
  thickness: 0.3
  appearance: {shade: 0.2088, texture_seed: 1945755417}
  passage: {shape: cube, y: -0.6288, z: 1.7614, size: 1.9141}
  mesh: meshes/wall_02.obj
- x: 15.3518
  thickness: 0.3
  appearance: {shade: 0.6537, texture_seed: 966684158}
  passage: {shape: sphere, y: 0.3785, z: 2.1367, size: 1.8758}
  mesh: meshes/wall_03.obj
- x: 19.877
  thickness: 0.3
  appearance: {shade: 0.3303, texture_seed: 766070151}
  passage: {shape: cube, y: -0.7291, z: 1.6988, size: 2.2613}
  mesh: meshes/wall_04.obj
- x: 24.2181
  thickness: 0.3
  appearance: {shade: 0.8176, texture_seed: 1193417424}
  passage: {shape: sphere, y: -1.4139, z: 2.1134, size: 1.8132}
  mesh: meshes/wall_05.obj
- x: 28.0339
  thickness: 0.3
  appearance: {shade: 0.316, texture_seed: 612276727}
  passage: {shape: cube, y: -0.9757, z: 1.977, size: 1.6114}
  mesh: meshes/wall_06.obj
- x: 32.1029
  thickness: 0.3
  appearance: {shade: 0.6979, texture_seed: 634492167}
  passage: {shape: sphere, y: -0.2912, z: 1.3579, size: 1.6169}
  mesh: meshes/wall_07.obj
