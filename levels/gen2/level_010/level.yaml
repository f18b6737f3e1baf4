format_version: 1
name: level_010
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
  appearance: {shade: 0.1645, texture_seed: 1822693441}
  passage: {shape: sphere, y: -0.9911, z: 1.8445, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7653, texture_seed: 1539362904}
  passage: {shape: sphere, y: -0.4877, z: 2.0315, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2396, texture_seed: 475040354}
  passage: {shape: sphere, y: 0.2285, z: 1.2499, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7397, texture_seed: 899482482}
  passage: {shape: sphere, y: -0.8837, z: 2.0222, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1284, texture_seed: 358814454}
  passage: {shape: sphere, y: -0.0515, z: 1.3626, size: 2.0}
  mesh: meshes/wall_04.obj
