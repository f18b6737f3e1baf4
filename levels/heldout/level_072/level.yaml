format_version: 1
name: level_072
seed: 4000
corridor: {length: 31.5406, width: 6.0, height: 4.0, shade: 0.4084}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.5406
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7373, texture_seed: 1914238679}
  passage: {shape: sphere, y: 1.4532, z: 1.4297, size: 2.0969}
  mesh: meshes/wall_00.obj
- x: 8.2918
  thickness: 0.3
  appearance: {shade: 0.269, texture_seed: 2070285649}
  passage: {shape: sphere, y: 1.0689, z: 2.097, size: 1.6838}
  mesh: meshes/wall_01.obj
- x: 11.4727
  thickness: 0.3
  appearance: {shade: 0.7174, texture_seed: 117776609}
  passage: {shape: cube, y: -0.0063, z: 1.5059, size: 1.6921}
  mesh: meshes/wall_02.obj
- x: 16.2974
  thickness: 0.3
  appearance: {shade: 0.1971, texture_seed: 333458888}
  passage: {shape: sphere, y: 0.4861, z: 2.2196, size: 1.6212}
  mesh: meshes/wall_03.obj
- x: 20.8843
  thickness: 0.3
  appearance: {shade: 0.8698, texture_seed: 1843494395}
  passage: {shape: sphere, y: 0.3705, z: 2.6259, size: 1.9195}
  mesh: meshes/wall_04.obj
- x: 24.472
  thickness: 0.3
  appearance: {shade: 0.1745, texture_seed: 1177117543}
  passage: {shape: cube, y: 1.4919, z: 2.7651, size: 1.6863}
  mesh: meshes/wall_05.obj
- x: 28.9906
  thickness: 0.3
  appearance: {shade: 0.8287, texture_seed: 1596638290}
  passage: {shape: sphere, y: 0.6865, z: 2.3224, size: 2.2973}
  mesh: meshes/wall_06.obj
