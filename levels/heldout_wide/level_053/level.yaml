format_version: 1
name: level_053
seed: 5000
corridor: {length: 45.0406, width: 6.0, height: 4.0, shade: 0.4506}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 43.0406
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3583, texture_seed: 1596651041}
  passage: {shape: sphere, y: 1.0977, z: 1.8991, size: 1.4693}
  mesh: meshes/wall_00.obj
- x: 8.3156
  thickness: 0.3
  appearance: {shade: 0.7596, texture_seed: 480773473}
  passage: {shape: sphere, y: -0.2783, z: 2.2218, size: 1.6188}
  mesh: meshes/wall_01.obj
- x: 14.1645
  thickness: 0.3
  appearance: {shade: 0.1686, texture_seed: 1655070536}
  passage: {shape: cube, y: 0.4482, z: 2.2211, size: 1.9036}
  mesh: meshes/wall_02.obj
- x: 19.8767
  thickness: 0.3
  appearance: {shade: 0.7903, texture_seed: 1754560628}
  passage: {shape: sphere, y: -1.0231, z: 2.5477, size: 2.1007}
  mesh: meshes/wall_03.obj
- x: 24.7176
  thickness: 0.3
  appearance: {shade: 0.2641, texture_seed: 132177120}
  passage: {shape: sphere, y: 0.4182, z: 1.5915, size: 1.7221}
  mesh: meshes/wall_04.obj
- x: 27.8266
  thickness: 0.3
  appearance: {shade: 0.6162, texture_seed: 435296465}
  passage: {shape: cube, y: 0.7719, z: 1.8304, size: 1.0718}
  mesh: meshes/wall_05.obj
- x: 32.3361
  thickness: 0.3
  appearance: {shade: 0.28, texture_seed: 971937953}
  passage: {shape: sphere, y: 0.0817, z: 2.1044, size: 1.3941}
  mesh: meshes/wall_06.obj
- x: 37.4119
  thickness: 0.3
  appearance: {shade: 0.673, texture_seed: 732410110}
  passage: {shape: sphere, y: 0.9088, z: 2.375, size: 2.0388}
  mesh: meshes/wall_07.obj
- x: 42.4906
  thickness: 0.3
  appearance: {shade: 0.2256, texture_seed: 1106240432}
  passage: {shape: sphere, y: -0.3442, z: 1.2083, size: 1.356}
  mesh: meshes/wall_08.obj
