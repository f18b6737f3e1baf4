format_version: 1
name: level_005
seed: 3000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2513, texture_seed: 1673246476}
  passage: {shape: sphere, y: 0.8653, z: 1.2739, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7925, texture_seed: 1281011913}
  passage: {shape: sphere, y: 0.322, z: 1.3274, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2639, texture_seed: 2011553999}
  passage: {shape: sphere, y: 0.7288, z: 1.4404, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8056, texture_seed: 962005940}
  passage: {shape: sphere, y: 0.8759, z: 2.1029, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1526, texture_seed: 1338898028}
  passage: {shape: sphere, y: -0.046, z: 1.5088, size: 2.0}
  mesh: meshes/wall_04.obj
