format_version: 1
name: level_010
seed: 4000
corridor: {length: 20.5751, width: 6.0, height: 4.0, shade: 0.6649}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.5751
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2998, texture_seed: 619206641}
  passage: {shape: sphere, y: -0.0439, z: 1.7631, size: 1.698}
  mesh: meshes/wall_00.obj
- x: 7.5266
  thickness: 0.3
  appearance: {shade: 0.7521, texture_seed: 797654491}
  passage: {shape: cube, y: 0.3092, z: 1.3318, size: 1.6445}
  mesh: meshes/wall_01.obj
- x: 10.8627
  thickness: 0.3
  appearance: {shade: 0.1404, texture_seed: 993717369}
  passage: {shape: sphere, y: -0.0315, z: 1.7838, size: 2.2565}
  mesh: meshes/wall_02.obj
- x: 14.5943
  thickness: 0.3
  appearance: {shade: 0.7678, texture_seed: 908954706}
  passage: {shape: cube, y: 0.2478, z: 2.239, size: 2.3102}
  mesh: meshes/wall_03.obj
- x: 18.0251
  thickness: 0.3
  appearance: {shade: 0.331, texture_seed: 1716334611}
  passage: {shape: cube, y: 0.7995, z: 2.5868, size: 1.9782}
  mesh: meshes/wall_04.obj
