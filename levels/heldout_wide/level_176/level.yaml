format_version: 1
name: level_176
seed: 5000
corridor: {length: 28.0463, width: 6.0, height: 4.0, shade: 0.618}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.0463
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3493, texture_seed: 200686814}
  passage: {shape: cube, y: -0.4889, z: 2.7487, size: 1.8205}
  mesh: meshes/wall_00.obj
- x: 9.2373
  thickness: 0.3
  appearance: {shade: 0.7503, texture_seed: 1148022495}
  passage: {shape: sphere, y: 0.0739, z: 1.6208, size: 2.1314}
  mesh: meshes/wall_01.obj
- x: 13.5896
  thickness: 0.3
  appearance: {shade: 0.2256, texture_seed: 1010589236}
  passage: {shape: sphere, y: -0.73, z: 1.8912, size: 1.5916}
  mesh: meshes/wall_02.obj
- x: 17.2734
  thickness: 0.3
  appearance: {shade: 0.8803, texture_seed: 14947154}
  passage: {shape: cube, y: -0.7977, z: 2.5316, size: 2.3876}
  mesh: meshes/wall_03.obj
- x: 21.2371
  thickness: 0.3
  appearance: {shade: 0.2688, texture_seed: 599883140}
  passage: {shape: cube, y: -0.9481, z: 2.0811, size: 1.8741}
  mesh: meshes/wall_04.obj
- x: 25.4963
  thickness: 0.3
  appearance: {shade: 0.7503, texture_seed: 1261992118}
  passage: {shape: cube, y: -1.1642, z: 2.5602, size: 2.2218}
  mesh: meshes/wall_05.obj
