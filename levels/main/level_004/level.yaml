format_version: 1
name: level_004
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2373, texture_seed: 1333119463}
  passage: {shape: cube, y: 0.5668, z: 2.0586, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7367, texture_seed: 1640250022}
  passage: {shape: cube, y: 1.2734, z: 2.3753, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3154, texture_seed: 569377822}
  passage: {shape: cube, y: 1.13, z: 1.6302, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7542, texture_seed: 894384236}
  passage: {shape: cube, y: 0.519, z: 2.1629, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2857, texture_seed: 911891921}
  passage: {shape: cube, y: 1.1803, z: 2.7801, size: 2.0}
  mesh: meshes/wall_04.obj
