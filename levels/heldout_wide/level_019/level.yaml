format_version: 1
name: level_019
seed: 5000
corridor: {length: 22.9512, width: 6.0, height: 4.0, shade: 0.5806}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.9512
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2956, texture_seed: 2054098766}
  passage: {shape: cube, y: -0.7085, z: 2.6305, size: 2.306}
  mesh: meshes/wall_00.obj
- x: 8.6525
  thickness: 0.3
  appearance: {shade: 0.6108, texture_seed: 1206870726}
  passage: {shape: sphere, y: 1.0836, z: 1.318, size: 1.1811}
  mesh: meshes/wall_01.obj
- x: 14.5547
  thickness: 0.3
  appearance: {shade: 0.0843, texture_seed: 1105438416}
  passage: {shape: sphere, y: -0.8237, z: 1.7711, size: 1.536}
  mesh: meshes/wall_02.obj
- x: 20.4012
  thickness: 0.3
  appearance: {shade: 0.8568, texture_seed: 479100592}
  passage: {shape: sphere, y: 1.4449, z: 1.757, size: 2.3794}
  mesh: meshes/wall_03.obj
