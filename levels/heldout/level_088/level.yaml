format_version: 1
name: level_088
seed: 4000
corridor: {length: 29.3089, width: 6.0, height: 4.0, shade: 0.605}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.3089
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1996, texture_seed: 332147662}
  passage: {shape: cube, y: -0.6198, z: 1.9835, size: 2.3772}
  mesh: meshes/wall_00.obj
- x: 7.3824
  thickness: 0.3
  appearance: {shade: 0.7357, texture_seed: 9098105}
  passage: {shape: cube, y: -0.7763, z: 2.284, size: 1.689}
  mesh: meshes/wall_01.obj
- x: 10.6673
  thickness: 0.3
  appearance: {shade: 0.2638, texture_seed: 1558303225}
  passage: {shape: cube, y: -0.4449, z: 1.6889, size: 1.8851}
  mesh: meshes/wall_02.obj
- x: 15.1809
  thickness: 0.3
  appearance: {shade: 0.7363, texture_seed: 554949944}
  passage: {shape: cube, y: -0.117, z: 2.1764, size: 2.1405}
  mesh: meshes/wall_03.obj
- x: 20.0282
  thickness: 0.3
  appearance: {shade: 0.3594, texture_seed: 1579414077}
  passage: {shape: cube, y: 0.3957, z: 2.6519, size: 1.6272}
  mesh: meshes/wall_04.obj
- x: 23.1974
  thickness: 0.3
  appearance: {shade: 0.626, texture_seed: 1853112850}
  passage: {shape: sphere, y: -0.19, z: 2.6629, size: 2.2307}
  mesh: meshes/wall_05.obj
- x: 26.7589
  thickness: 0.3
  appearance: {shade: 0.2658, texture_seed: 1636717840}
  passage: {shape: sphere, y: -1.3404, z: 2.0174, size: 1.7941}
  mesh: meshes/wall_06.obj
