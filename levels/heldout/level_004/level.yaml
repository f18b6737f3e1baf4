format_version: 1
name: level_004
seed: 4000
corridor: {length: 29.0096, width: 6.0, height: 4.0, shade: 0.5878}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.0096
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1161, texture_seed: 2034292746}
  passage: {shape: cube, y: 0.2449, z: 1.7294, size: 2.1751}
  mesh: meshes/wall_00.obj
- x: 7.57
  thickness: 0.3
  appearance: {shade: 0.7705, texture_seed: 2078941351}
  passage: {shape: cube, y: -0.786, z: 1.2624, size: 1.6375}
  mesh: meshes/wall_01.obj
- x: 11.5095
  thickness: 0.3
  appearance: {shade: 0.0876, texture_seed: 993423787}
  passage: {shape: sphere, y: 0.0689, z: 1.3489, size: 2.1103}
  mesh: meshes/wall_02.obj
- x: 15.6242
  thickness: 0.3
  appearance: {shade: 0.6996, texture_seed: 1412531813}
  passage: {shape: sphere, y: -0.9882, z: 1.6883, size: 2.2969}
  mesh: meshes/wall_03.obj
- x: 18.8735
  thickness: 0.3
  appearance: {shade: 0.3059, texture_seed: 663020793}
  passage: {shape: cube, y: -0.2765, z: 2.0895, size: 1.6189}
  mesh: meshes/wall_04.obj
- x: 22.297
  thickness: 0.3
  appearance: {shade: 0.8911, texture_seed: 1095815259}
  passage: {shape: sphere, y: 0.7925, z: 2.5241, size: 2.1122}
  mesh: meshes/wall_05.obj
- x: 26.4596
  thickness: 0.3
  appearance: {shade: 0.2134, texture_seed: 1196364652}
  passage: {shape: sphere, y: 0.7752, z: 2.318, size: 1.8061}
  mesh: meshes/wall_06.obj
