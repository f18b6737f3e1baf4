format_version: 1
name: level_099
seed: 4000
corridor: {length: 30.6222, width: 6.0, height: 4.0, shade: 0.6303}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 28.6222
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7883, texture_seed: 318686328}
  passage: {shape: sphere, y: 1.2846, z: 2.4824, size: 2.2101}
  mesh: meshes/wall_00.obj
- x: 8.2115
  thickness: 0.3
  appearance: {shade: 0.2546, texture_seed: 94243240}
  passage: {shape: sphere, y: 0.6761, z: 2.5715, size: 1.9214}
  mesh: meshes/wall_01.obj
- x: 11.2935
  thickness: 0.3
  appearance: {shade: 0.8787, texture_seed: 846650012}
  passage: {shape: sphere, y: 0.1049, z: 2.5754, size: 2.2337}
  mesh: meshes/wall_02.obj
- x: 15.4873
  thickness: 0.3
  appearance: {shade: 0.157, texture_seed: 1292053256}
  passage: {shape: sphere, y: 0.2751, z: 2.4517, size: 1.6316}
  mesh: meshes/wall_03.obj
- x: 20.4811
  thickness: 0.3
  appearance: {shade: 0.8011, texture_seed: 557329054}
  passage: {shape: sphere, y: -0.2847, z: 1.9238, size: 2.341}
  mesh: meshes/wall_04.obj
- x: 24.4915
  thickness: 0.3
  appearance: {shade: 0.2131, texture_seed: 314935930}
  passage: {shape: cube, y: -0.9861, z: 2.1778, size: 2.1265}
  mesh: meshes/wall_05.obj
- x: 28.0722
  thickness: 0.3
  appearance: {shade: 0.6566, texture_seed: 88013419}
  passage: {shape: cube, y: 0.0101, z: 2.4186, size: 1.8306}
  mesh: meshes/wall_06.obj
