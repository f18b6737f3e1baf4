format_version: 1
name: level_130
seed: 5000
corridor: {length: 61.1625, width: 6.0, height: 4.0, shade: 0.682}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 59.1625
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3583, texture_seed: 676802599}
  passage: {shape: sphere, y: 0.4136, z: 1.5675, size: 2.222}
  mesh: meshes/wall_00.obj
- x: 8.8619
  thickness: 0.3
  appearance: {shade: 0.6062, texture_seed: 1463470281}
  passage: {shape: cube, y: 1.0956, z: 2.616, size: 1.4765}
  mesh: meshes/wall_01.obj
- x: 12.4714
  thickness: 0.3
  appearance: {shade: 0.209, texture_seed: 2094285874}
  passage: {shape: cube, y: 0.0016, z: 2.2388, size: 1.4495}
  mesh: meshes/wall_02.obj
- x: 16.9129
  thickness: 0.3
  appearance: {shade: 0.6737, texture_seed: 1347538259}
  passage: {shape: sphere, y: 0.5229, z: 1.8477, size: 1.7356}
  mesh: meshes/wall_03.obj
- x: 20.4447
  thickness: 0.3
  appearance: {shade: 0.2837, texture_seed: 849325161}
  passage: {shape: cube, y: -0.0946, z: 2.3362, size: 1.7471}
  mesh: meshes/wall_04.obj
- x: 23.8027
  thickness: 0.3
  appearance: {shade: 0.6981, texture_seed: 1757570978}
  passage: {shape: cube, y: -0.0772, z: 2.6642, size: 1.0807}
  mesh: meshes/wall_05.obj
- x: 29.0648
  thickness: 0.3
  appearance: {shade: 0.3359, texture_seed: 489171085}
  passage: {shape: sphere, y: -0.952, z: 1.253, size: 1.3161}
  mesh: meshes/wall_06.obj
- x: 35.0472
  thickness: 0.3
  appearance: {shade: 0.8416, texture_seed: 1907328024}
  passage: {shape: sphere, y: 0.8182, z: 1.6804, size: 2.3651}
  mesh: meshes/wall_07.obj
- x: 40.7157
  thickness: 0.3
  appearance: {shade: 0.3178, texture_seed: 1447071331}
  passage: {shape: cube, y: -0.9021, z: 1.6887, size: 1.3765}
  mesh: meshes/wall_08.obj
- x: 44.1237
  thickness: 0.3
  appearance: {shade: 0.7653, texture_seed: 1251166975}
  passage: {shape: cube, y: -0.411, z: 1.265, size: 1.4703}
  mesh: meshes/wall_09.obj
- x: 47.236
  thickness: 0.3
  appearance: {shade: 0.1336, texture_seed: 839696402}
  passage: {shape: cube, y: -0.6896, z: 2.4921, size: 1.511}
  mesh: meshes/wall_10.obj
- x: 50.468
  thickness: 0.3
  appearance: {shade: 0.7113, texture_seed: 1500963312}
  passage: {shape: sphere, y: 1.2716, z: 2.0378, size: 1.4233}
  mesh: meshes/wall_11.obj
- x: 54.513
  thickness: 0.3
  appearance: {shade: 0.2219, texture_seed: 1932450386}
  passage: {shape: sphere, y: 0.5323, z: 2.2702, size: 2.153}
  mesh: meshes/wall_12.obj
- x: 58.6125
  thickness: 0.3
  appearance: {shade: 0.7779, texture_seed: 885888615}
  passage: {shape: cube, y: -0.2665, z: 2.5886, size: 1.6603}
  mesh: meshes/wall_13.obj
