format_version: 1
name: level_021
seed: 5000
corridor: {length: 68.3033, width: 6.0, height: 4.0, shade: 0.5028}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 66.3033
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7674, texture_seed: 515833595}
  passage: {shape: sphere, y: -1.3408, z: 1.8682, size: 1.6503}
  mesh: meshes/wall_00.obj
- x: 8.6341
  thickness: 0.3
  appearance: {shade: 0.1524, texture_seed: 1313914130}
  passage: {shape: cube, y: -0.6772, z: 1.3522, size: 1.9258}
  mesh: meshes/wall_01.obj
- x: 12.2196
  thickness: 0.3
  appearance: {shade: 0.8703, texture_seed: 1463510310}
  passage: {shape: sphere, y: 0.709, z: 1.5708, size: 1.5922}
  mesh: meshes/wall_02.obj
- x: 17.5282
  thickness: 0.3
  appearance: {shade: 0.1156, texture_seed: 1577247086}
  passage: {shape: sphere, y: 0.4869, z: 1.7152, size: 1.3114}
  mesh: meshes/wall_03.obj
- x: 22.4123
  thickness: 0.3
  appearance: {shade: 0.7351, texture_seed: 1902136573}
  passage: {shape: sphere, y: -0.6928, z: 1.589, size: 2.3203}
  mesh: meshes/wall_04.obj
- x: 27.8601
  thickness: 0.3
  appearance: {shade: 0.3224, texture_seed: 1186944206}
  passage: {shape: sphere, y: -1.0621, z: 1.8594, size: 1.1028}
  mesh: meshes/wall_05.obj
- x: 33.1385
  thickness: 0.3
  appearance: {shade: 0.6027, texture_seed: 1834104622}
  passage: {shape: cube, y: 0.9512, z: 1.3964, size: 1.5822}
  mesh: meshes/wall_06.obj
- x: 37.5146
  thickness: 0.3
  appearance: {shade: 0.0977, texture_seed: 516036254}
  passage: {shape: sphere, y: 1.2049, z: 1.2352, size: 1.1765}
  mesh: meshes/wall_07.obj
- x: 43.0289
  thickness: 0.3
  appearance: {shade: 0.8728, texture_seed: 1098219609}
  passage: {shape: cube, y: 1.392, z: 2.342, size: 1.0933}
  mesh: meshes/wall_08.obj
- x: 47.6156
  thickness: 0.3
  appearance: {shade: 0.1198, texture_seed: 1934720715}
  passage: {shape: cube, y: 0.956, z: 1.6283, size: 1.2304}
  mesh: meshes/wall_09.obj
- x: 51.7192
  thickness: 0.3
  appearance: {shade: 0.824, texture_seed: 531541998}
  passage: {shape: cube, y: -0.8478, z: 2.4577, size: 1.4503}
  mesh: meshes/wall_10.obj
- x: 57.2317
  thickness: 0.3
  appearance: {shade: 0.2478, texture_seed: 840822940}
  passage: {shape: sphere, y: 1.2789, z: 2.2889, size: 1.1895}
  mesh: meshes/wall_11.obj
- x: 61.8226
  thickness: 0.3
  appearance: {shade: 0.7736, texture_seed: 706173551}
  passage: {shape: sphere, y: 0.7068, z: 1.5222, size: 2.1609}
  mesh: meshes/wall_12.obj
- x: 65.7533
  thickness: 0.3
  appearance: {shade: 0.2224, texture_seed: 2009042324}
  passage: {shape: cube, y: -1.1266, z: 1.778, size: 1.6563}
  mesh: meshes/wall_13.obj
