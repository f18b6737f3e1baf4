format_version: 1
name: level_073
seed: 4000
corridor: {length: 28.1979, width: 6.0, height: 4.0, shade: 0.4791}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.1979
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.085, texture_seed: 1183475991}
  passage: {shape: cube, y: 0.5516, z: 1.8303, size: 2.0066}
  mesh: meshes/wall_00.obj
- x: 8.3893
  thickness: 0.3
  appearance: {shade: 0.6113, texture_seed: 422871109}
  passage: {shape: sphere, y: 1.1854, z: 1.3385, size: 1.8}
  mesh: meshes/wall_01.obj
- x: 12.579
  thickness: 0.3
  appearance: {shade: 0.2657, texture_seed: 1877529352}
  passage: {shape: cube, y: 1.3613, z: 2.0127, size: 2.3855}
  mesh: meshes/wall_02.obj
- x: 16.7234
  thickness: 0.3
  appearance: {shade: 0.6257, texture_seed: 82932620}
  passage: {shape: sphere, y: 0.8035, z: 2.246, size: 2.0564}
  mesh: meshes/wall_03.obj
- x: 20.9919
  thickness: 0.3
  appearance: {shade: 0.3239, texture_seed: 1979787168}
  passage: {shape: cube, y: 0.3078, z: 2.5604, size: 2.2287}
  mesh: meshes/wall_04.obj
- x: 25.6479
  thickness: 0.3
  appearance: {shade: 0.8094, texture_seed: 820627225}
  passage: {shape: cube, y: -0.3481, z: 2.7824, size: 1.9637}
  mesh: meshes/wall_05.obj
