format_version: 1
name: level_149
seed: 5000
corridor: {length: 31.5769, width: 6.0, height: 4.0, shade: 0.6831}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.5769
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2759, texture_seed: 887728526}
  passage: {shape: cube, y: -1.2414, z: 2.2683, size: 1.5202}
  mesh: meshes/wall_00.obj
- x: 8.7545
  thickness: 0.3
  appearance: {shade: 0.6165, texture_seed: 987517976}
  passage: {shape: sphere, y: -0.824, z: 2.6884, size: 1.8372}
  mesh: meshes/wall_01.obj
- x: 13.2428
  thickness: 0.3
  appearance: {shade: 0.2784, texture_seed: 1285924773}
  passage: {shape: sphere, y: -1.1856, z: 1.5715, size: 2.328}
  mesh: meshes/wall_02.obj
- x: 16.7256
  thickness: 0.3
  appearance: {shade: 0.5869, texture_seed: 128746749}
  passage: {shape: cube, y: -1.3833, z: 1.9399, size: 1.6445}
  mesh: meshes/wall_03.obj
- x: 20.5551
  thickness: 0.3
  appearance: {shade: 0.3435, texture_seed: 1271804264}
  passage: {shape: sphere, y: 1.0676, z: 1.8713, size: 1.1114}
  mesh: meshes/wall_04.obj
- x: 25.6627
  thickness: 0.3
  appearance: {shade: 0.6838, texture_seed: 2103122573}
  passage: {shape: cube, y: -0.0757, z: 2.0628, size: 1.099}
  mesh: meshes/wall_05.obj
- x: 29.0269
  thickness: 0.3
  appearance: {shade: 0.1192, texture_seed: 1670886792}
  passage: {shape: sphere, y: -0.2173, z: 2.6221, size: 1.7289}
  mesh: meshes/wall_06.obj
