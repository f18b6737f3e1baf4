format_version: 1
name: level_012
seed: 4000
corridor: {length: 17.7922, width: 6.0, height: 4.0, shade: 0.6608}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.7922
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1643, texture_seed: 60851296}
  passage: {shape: cube, y: 1.2748, z: 2.6076, size: 1.6008}
  mesh: meshes/wall_00.obj
- x: 8.1372
  thickness: 0.3
  appearance: {shade: 0.6758, texture_seed: 1248740975}
  passage: {shape: sphere, y: 0.1713, z: 1.8703, size: 1.7324}
  mesh: meshes/wall_01.obj
- x: 11.5652
  thickness: 0.3
  appearance: {shade: 0.3208, texture_seed: 733359209}
  passage: {shape: cube, y: -0.4789, z: 1.5112, size: 2.3601}
  mesh: meshes/wall_02.obj
- x: 15.2422
  thickness: 0.3
  appearance: {shade: 0.8184, texture_seed: 2129318882}
  passage: {shape: sphere, y: -0.9995, z: 2.0723, size: 2.1052}
  mesh: meshes/wall_03.obj
