format_version: 1
name: level_046
seed: 4000
corridor: {length: 29.0281, width: 6.0, height: 4.0, shade: 0.456}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.0281
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1677, texture_seed: 395561033}
  passage: {shape: cube, y: 0.574, z: 1.5722, size: 1.7205}
  mesh: meshes/wall_00.obj
- x: 7.4054
  thickness: 0.3
  appearance: {shade: 0.7675, texture_seed: 1041660676}
  passage: {shape: sphere, y: 1.1894, z: 2.3016, size: 2.2451}
  mesh: meshes/wall_01.obj
- x: 11.7107
  thickness: 0.3
  appearance: {shade: 0.1157, texture_seed: 608010994}
  passage: {shape: cube, y: 0.0555, z: 1.6864, size: 2.3452}
  mesh: meshes/wall_02.obj
- x: 15.1906
  thickness: 0.3
  appearance: {shade: 0.6138, texture_seed: 1278489204}
  passage: {shape: cube, y: 1.1034, z: 1.7513, size: 1.8615}
  mesh: meshes/wall_03.obj
- x: 18.3798
  thickness: 0.3
  appearance: {shade: 0.0944, texture_seed: 2041647528}
  passage: {shape: cube, y: 0.5398, z: 1.5981, size: 2.0645}
  mesh: meshes/wall_04.obj
- x: 23.0674
  thickness: 0.3
  appearance: {shade: 0.6292, texture_seed: 1111159666}
  passage: {shape: cube, y: 0.7208, z: 1.4426, size: 1.7873}
  mesh: meshes/wall_05.obj
- x: 26.4781
  thickness: 0.3
  appearance: {shade: 0.1898, texture_seed: 381468286}
  passage: {shape: sphere, y: 0.632, z: 1.2698, size: 1.9501}
  mesh: meshes/wall_06.obj
