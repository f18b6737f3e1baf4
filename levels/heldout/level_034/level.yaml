format_version: 1
name: level_034
seed: 4000
corridor: {length: 29.3045, width: 6.0, height: 4.0, shade: 0.6904}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.3045
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6973, texture_seed: 739845292}
  passage: {shape: sphere, y: -0.2064, z: 2.3455, size: 2.0012}
  mesh: meshes/wall_00.obj
- x: 7.9663
  thickness: 0.3
  appearance: {shade: 0.187, texture_seed: 675629651}
  passage: {shape: cube, y: 0.3943, z: 2.6265, size: 1.7839}
  mesh: meshes/wall_01.obj
- x: 12.0403
  thickness: 0.3
  appearance: {shade: 0.8431, texture_seed: 541993395}
  passage: {shape: cube, y: 0.1705, z: 2.2766, size: 1.9969}
  mesh: meshes/wall_02.obj
- x: 15.1339
  thickness: 0.3
  appearance: {shade: 0.1704, texture_seed: 725454824}
  passage: {shape: cube, y: 0.3053, z: 1.6122, size: 1.94}
  mesh: meshes/wall_03.obj
- x: 18.6139
  thickness: 0.3
  appearance: {shade: 0.809, texture_seed: 1918194935}
  passage: {shape: sphere, y: -0.4164, z: 2.2271, size: 1.6608}
  mesh: meshes/wall_04.obj
- x: 22.0623
  thickness: 0.3
  appearance: {shade: 0.1281, texture_seed: 1420278245}
  passage: {shape: sphere, y: -0.8161, z: 2.6169, size: 1.6965}
  mesh: meshes/wall_05.obj
- x: 26.7545
  thickness: 0.3
  appearance: {shade: 0.8047, texture_seed: 1793617521}
  passage: {shape: cube, y: -0.7444, z: 2.1751, size: 2.2103}
  mesh: meshes/wall_06.obj
