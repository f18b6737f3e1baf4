format_version: 1
name: level_184
seed: 5000
corridor: {length: 26.6054, width: 6.0, height: 4.0, shade: 0.48}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.6054
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2326, texture_seed: 376708191}
  passage: {shape: sphere, y: -1.0464, z: 2.7946, size: 1.1021}
  mesh: meshes/wall_00.obj
- x: 7.442
  thickness: 0.3
  appearance: {shade: 0.8324, texture_seed: 1142426792}
  passage: {shape: sphere, y: -0.5033, z: 2.6454, size: 1.7292}
  mesh: meshes/wall_01.obj
- x: 12.8887
  thickness: 0.3
  appearance: {shade: 0.2101, texture_seed: 1529287540}
  passage: {shape: cube, y: -1.1384, z: 1.5608, size: 2.2389}
  mesh: meshes/wall_02.obj
- x: 18.5211
  thickness: 0.3
  appearance: {shade: 0.7531, texture_seed: 1067581461}
  passage: {shape: sphere, y: 0.3893, z: 2.7829, size: 1.7487}
  mesh: meshes/wall_03.obj
- x: 24.0554
  thickness: 0.3
  appearance: {shade: 0.2625, texture_seed: 1821722353}
  passage: {shape: sphere, y: 0.3638, z: 2.1732, size: 1.8344}
  mesh: meshes/wall_04.obj
