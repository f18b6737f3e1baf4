format_version: 1
name: level_086
seed: 5000
corridor: {length: 63.948, width: 6.0, height: 4.0, shade: 0.678}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 61.948
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2694, texture_seed: 826981477}
  passage: {shape: cube, y: -1.1142, z: 1.5901, size: 1.1421}
  mesh: meshes/wall_00.obj
- x: 8.0555
  thickness: 0.3
  appearance: {shade: 0.6128, texture_seed: 1109170307}
  passage: {shape: sphere, y: -1.3729, z: 2.728, size: 2.1256}
  mesh: meshes/wall_01.obj
- x: 13.5006
  thickness: 0.3
  appearance: {shade: 0.3416, texture_seed: 1007462178}
  passage: {shape: cube, y: -0.5457, z: 1.4135, size: 1.1124}
  mesh: meshes/wall_02.obj
- x: 17.3157
  thickness: 0.3
  appearance: {shade: 0.8409, texture_seed: 867285054}
  passage: {shape: cube, y: -1.4865, z: 2.2243, size: 2.0512}
  mesh: meshes/wall_03.obj
- x: 23.1537
  thickness: 0.3
  appearance: {shade: 0.136, texture_seed: 2033554934}
  passage: {shape: cube, y: -0.2777, z: 1.9263, size: 1.8941}
  mesh: meshes/wall_04.obj
- x: 27.5931
  thickness: 0.3
  appearance: {shade: 0.6694, texture_seed: 823022703}
  passage: {shape: cube, y: -0.6498, z: 1.6492, size: 1.7712}
  mesh: meshes/wall_05.obj
- x: 33.0043
  thickness: 0.3
  appearance: {shade: 0.1542, texture_seed: 1723649284}
  passage: {shape: cube, y: -0.9308, z: 1.7681, size: 1.9989}
  mesh: meshes/wall_06.obj
- x: 37.9771
  thickness: 0.3
  appearance: {shade: 0.8515, texture_seed: 1431922817}
  passage: {shape: cube, y: -0.2144, z: 1.6057, size: 1.933}
  mesh: meshes/wall_07.obj
- x: 42.4927
  thickness: 0.3
  appearance: {shade: 0.33, texture_seed: 44566332}
  passage: {shape: cube, y: 0.5847, z: 2.5721, size: 1.4912}
  mesh: meshes/wall_08.obj
- x: 47.5122
  thickness: 0.3
  appearance: {shade: 0.8546, texture_seed: 259760441}
  passage: {shape: cube, y: -1.0337, z: 2.2033, size: 1.9247}
  mesh: meshes/wall_09.obj
- x: 50.6789
  thickness: 0.3
  appearance: {shade: 0.1589, texture_seed: 325064120}
  passage: {shape: sphere, y: 0.4514, z: 2.1918, size: 1.2289}
  mesh: meshes/wall_10.obj
- x: 54.0103
  thickness: 0.3
  appearance: {shade: 0.7752, texture_seed: 1224954743}
  passage: {shape: cube, y: 0.7958, z: 1.8417, size: 1.747}
  mesh: meshes/wall_11.obj
- x: 57.7899
  thickness: 0.3
  appearance: {shade: 0.3416, texture_seed: 149477451}
  passage: {shape: sphere, y: 0.8368, z: 2.1036, size: 1.3823}
  mesh: meshes/wall_12.obj
- x: 61.398
  thickness: 0.3
  appearance: {shade: 0.7229, texture_seed: 1240244227}
  passage: {shape: sphere, y: -0.4214, z: 1.6882, size: 1.0613}
  mesh: meshes/wall_13.obj
