format_version: 1
name: level_091
seed: 5000
corridor: {length: 50.3047, width: 6.0, height: 4.0, shade: 0.4353}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 48.3047
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.127, texture_seed: 64439535}
  passage: {shape: sphere, y: 0.7022, z: 1.8998, size: 2.1862}
  mesh: meshes/wall_00.obj
- x: 8.3315
  thickness: 0.3
  appearance: {shade: 0.8438, texture_seed: 1057200954}
  passage: {shape: sphere, y: -1.335, z: 2.6754, size: 1.439}
  mesh: meshes/wall_01.obj
- x: 12.4066
  thickness: 0.3
  appearance: {shade: 0.236, texture_seed: 1162694916}
  passage: {shape: cube, y: 1.3667, z: 1.8561, size: 1.9633}
  mesh: meshes/wall_02.obj
- x: 17.7449
  thickness: 0.3
  appearance: {shade: 0.6035, texture_seed: 1673506738}
  passage: {shape: sphere, y: 0.013, z: 1.4419, size: 2.2269}
  mesh: meshes/wall_03.obj
- x: 21.4822
  thickness: 0.3
  appearance: {shade: 0.1188, texture_seed: 771277329}
  passage: {shape: sphere, y: -0.9355, z: 1.6412, size: 1.6653}
  mesh: meshes/wall_04.obj
- x: 26.1019
  thickness: 0.3
  appearance: {shade: 0.8094, texture_seed: 333731737}
  passage: {shape: cube, y: 0.3974, z: 1.7802, size: 1.9627}
  mesh: meshes/wall_05.obj
- x: 29.7546
  thickness: 0.3
  appearance: {shade: 0.1826, texture_seed: 351237874}
  passage: {shape: cube, y: 0.1572, z: 2.365, size: 1.1112}
  mesh: meshes/wall_06.obj
- x: 34.3248
  thickness: 0.3
  appearance: {shade: 0.7685, texture_seed: 1312903567}
  passage: {shape: sphere, y: -0.3401, z: 1.6104, size: 2.2412}
  mesh: meshes/wall_07.obj
- x: 38.183
  thickness: 0.3
  appearance: {shade: 0.1759, texture_seed: 1132929388}
  passage: {shape: sphere, y: 0.0411, z: 1.4509, size: 2.3688}
  mesh: meshes/wall_08.obj
- x: 42.6722
  thickness: 0.3
  appearance: {shade: 0.5995, texture_seed: 1432547944}
  passage: {shape: cube, y: -0.4504, z: 2.1685, size: 1.072}
  mesh: meshes/wall_09.obj
- x: 47.7547
  thickness: 0.3
  appearance: {shade: 0.1414, texture_seed: 80209011}
  passage: {shape: sphere, y: 1.3653, z: 1.9841, size: 2.2999}
  mesh: meshes/wall_10.obj
