format_version: 1
name: level_108
seed: 5000
corridor: {length: 33.0257, width: 6.0, height: 4.0, shade: 0.4877}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.0257
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6583, texture_seed: 40449207}
  passage: {shape: sphere, y: -0.0889, z: 2.0026, size: 1.5214}
  mesh: meshes/wall_00.obj
- x: 7.7776
  thickness: 0.3
  appearance: {shade: 0.1007, texture_seed: 535109293}
  passage: {shape: sphere, y: -0.8103, z: 2.1278, size: 2.2127}
  mesh: meshes/wall_01.obj
- x: 10.9413
  thickness: 0.3
  appearance: {shade: 0.7718, texture_seed: 1533425062}
  passage: {shape: sphere, y: -1.0406, z: 1.6907, size: 1.074}
  mesh: meshes/wall_02.obj
- x: 15.8307
  thickness: 0.3
  appearance: {shade: 0.3394, texture_seed: 382448874}
  passage: {shape: sphere, y: -1.2058, z: 1.8853, size: 1.425}
  mesh: meshes/wall_03.obj
- x: 21.1158
  thickness: 0.3
  appearance: {shade: 0.8938, texture_seed: 157134395}
  passage: {shape: cube, y: 0.9517, z: 1.933, size: 1.7067}
  mesh: meshes/wall_04.obj
- x: 24.9793
  thickness: 0.3
  appearance: {shade: 0.2131, texture_seed: 1355113202}
  passage: {shape: sphere, y: -0.5412, z: 2.0799, size: 1.4102}
  mesh: meshes/wall_05.obj
- x: 30.4757
  thickness: 0.3
  appearance: {shade: 0.5918, texture_seed: 659617775}
  passage: {shape: sphere, y: 0.3997, z: 1.9665, size: 1.2654}
  mesh: meshes/wall_06.obj
