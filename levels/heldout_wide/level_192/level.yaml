format_version: 1
name: level_192
seed: 5000
corridor: {length: 52.935, width: 6.0, height: 4.0, shade: 0.6589}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 50.935
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1177, texture_seed: 1733234943}
  passage: {shape: sphere, y: 0.1875, z: 2.2602, size: 1.4592}
  mesh: meshes/wall_00.obj
- x: 6.9612
  thickness: 0.3
  appearance: {shade: 0.7883, texture_seed: 420277667}
  passage: {shape: sphere, y: 0.509, z: 2.003, size: 1.443}
  mesh: meshes/wall_01.obj
- x: 11.245
  thickness: 0.3
  appearance: {shade: 0.28, texture_seed: 1709951039}
  passage: {shape: cube, y: 0.1202, z: 1.6165, size: 2.2742}
  mesh: meshes/wall_02.obj
- x: 16.1877
  thickness: 0.3
  appearance: {shade: 0.8051, texture_seed: 1061321198}
  passage: {shape: cube, y: 0.5291, z: 1.4499, size: 1.2322}
  mesh: meshes/wall_03.obj
- x: 20.8493
  thickness: 0.3
  appearance: {shade: 0.2809, texture_seed: 138938197}
  passage: {shape: sphere, y: -1.2135, z: 1.258, size: 1.3934}
  mesh: meshes/wall_04.obj
- x: 23.9627
  thickness: 0.3
  appearance: {shade: 0.6083, texture_seed: 312311182}
  passage: {shape: cube, y: 1.1408, z: 1.9324, size: 1.0593}
  mesh: meshes/wall_05.obj
- x: 27.5225
  thickness: 0.3
  appearance: {shade: 0.1412, texture_seed: 51208418}
  passage: {shape: sphere, y: -1.3097, z: 2.4326, size: 1.7469}
  mesh: meshes/wall_06.obj
- x: 32.4636
  thickness: 0.3
  appearance: {shade: 0.6031, texture_seed: 1042720775}
  passage: {shape: cube, y: -0.8152, z: 1.584, size: 1.3461}
  mesh: meshes/wall_07.obj
- x: 38.1968
  thickness: 0.3
  appearance: {shade: 0.3465, texture_seed: 1724775217}
  passage: {shape: cube, y: 0.7221, z: 2.282, size: 1.2301}
  mesh: meshes/wall_08.obj
- x: 41.4125
  thickness: 0.3
  appearance: {shade: 0.722, texture_seed: 762301677}
  passage: {shape: sphere, y: -0.7416, z: 2.5553, size: 2.2212}
  mesh: meshes/wall_09.obj
- x: 45.5588
  thickness: 0.3
  appearance: {shade: 0.1388, texture_seed: 1396475076}
  passage: {shape: cube, y: 0.0659, z: 2.6875, size: 1.1214}
  mesh: meshes/wall_10.obj
- x: 50.385
  thickness: 0.3
  appearance: {shade: 0.8831, texture_seed: 562626770}
  passage: {shape: sphere, y: -0.2735, z: 1.4942, size: 1.3475}
  mesh: meshes/wall_11.obj
