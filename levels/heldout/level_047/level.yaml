format_version: 1
name: level_047
seed: 4000
corridor: {length: 26.5688, width: 6.0, height: 4.0, shade: 0.5597}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.5688
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1794, texture_seed: 99410531}
  passage: {shape: cube, y: 0.7892, z: 1.8772, size: 1.6505}
  mesh: meshes/wall_00.obj
- x: 8.089
  thickness: 0.3
  appearance: {shade: 0.81, texture_seed: 441847912}
  passage: {shape: cube, y: 0.6313, z: 1.9928, size: 1.643}
  mesh: meshes/wall_01.obj
- x: 12.3731
  thickness: 0.3
  appearance: {shade: 0.0887, texture_seed: 2034408588}
  passage: {shape: cube, y: -0.4191, z: 1.8976, size: 2.1975}
  mesh: meshes/wall_02.obj
- x: 16.0031
  thickness: 0.3
  appearance: {shade: 0.8981, texture_seed: 2037036148}
  passage: {shape: cube, y: 0.3195, z: 1.7158, size: 2.0192}
  mesh: meshes/wall_03.obj
- x: 19.1256
  thickness: 0.3
  appearance: {shade: 0.2616, texture_seed: 567243122}
  passage: {shape: sphere, y: -0.1144, z: 1.6424, size: 2.0673}
  mesh: meshes/wall_04.obj
- x: 24.0188
  thickness: 0.3
  appearance: {shade: 0.7576, texture_seed: 776906362}
  passage: {shape: cube, y: 0.8587, z: 2.4124, size: 2.1752}
  mesh: meshes/wall_05.obj
