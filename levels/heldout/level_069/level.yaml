format_version: 1
name: level_069
seed: 4000
corridor: {length: 20.2987, width: 6.0, height: 4.0, shade: 0.6565}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.2987
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.888, texture_seed: 2068828244}
  passage: {shape: cube, y: -0.266, z: 1.9474, size: 2.3271}
  mesh: meshes/wall_00.obj
- x: 7.3426
  thickness: 0.3
  appearance: {shade: 0.2341, texture_seed: 1325468341}
  passage: {shape: sphere, y: -1.1587, z: 2.3684, size: 1.6817}
  mesh: meshes/wall_01.obj
- x: 10.4305
  thickness: 0.3
  appearance: {shade: 0.8407, texture_seed: 698536299}
  passage: {shape: cube, y: -0.9799, z: 2.7181, size: 2.12}
  mesh: meshes/wall_02.obj
- x: 14.1571
  thickness: 0.3
  appearance: {shade: 0.0883, texture_seed: 78442752}
  passage: {shape: sphere, y: -0.7032, z: 2.5344, size: 1.7394}
  mesh: meshes/wall_03.obj
- x: 17.7487
  thickness: 0.3
  appearance: {shade: 0.8309, texture_seed: 1038838424}
  passage: {shape: cube, y: -1.2533, z: 2.5451, size: 2.2153}
  mesh: meshes/wall_04.obj
