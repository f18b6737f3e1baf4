format_version: 1
name: level_029
seed: 5000
corridor: {length: 23.318, width: 6.0, height: 4.0, shade: 0.5669}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 21.318
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6667, texture_seed: 647488989}
  passage: {shape: cube, y: 0.7537, z: 2.036, size: 1.9975}
  mesh: meshes/wall_00.obj
- x: 9.0661
  thickness: 0.3
  appearance: {shade: 0.1052, texture_seed: 1272515881}
  passage: {shape: sphere, y: -0.9872, z: 2.5612, size: 1.9692}
  mesh: meshes/wall_01.obj
- x: 14.1954
  thickness: 0.3
  appearance: {shade: 0.7865, texture_seed: 1608387352}
  passage: {shape: sphere, y: -0.4573, z: 1.3967, size: 1.6613}
  mesh: meshes/wall_02.obj
- x: 17.7449
  thickness: 0.3
  appearance: {shade: 0.0991, texture_seed: 2034827723}
  passage: {shape: cube, y: 1.3838, z: 1.9344, size: 2.1304}
  mesh: meshes/wall_03.obj
- x: 20.768
  thickness: 0.3
  appearance: {shade: 0.8734, texture_seed: 1337552883}
  passage: {shape: cube, y: 0.5356, z: 1.3511, size: 2.2685}
  mesh: meshes/wall_04.obj
