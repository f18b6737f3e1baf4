format_version: 1
name: level_013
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
  appearance: {shade: 0.1966, texture_seed: 42191294}
  passage: {shape: sphere, y: -0.5469, z: 1.7083, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8209, texture_seed: 1896489691}
  passage: {shape: sphere, y: 0.1378, z: 1.4802, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1346, texture_seed: 916878468}
  passage: {shape: sphere, y: -0.2032, z: 1.6697, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7818, texture_seed: 394266583}
  passage: {shape: sphere, y: -1.2733, z: 1.4778, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.296, texture_seed: 308791067}
  passage: {shape: sphere, y: -1.1535, z: 1.2309, size: 2.0}
  mesh: meshes/wall_04.obj
