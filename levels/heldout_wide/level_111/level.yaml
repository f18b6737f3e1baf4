format_version: 1
name: level_111
seed: 5000
corridor: {length: 59.9658, width: 6.0, height: 4.0, shade: 0.467}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 57.9658
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.823, texture_seed: 787781504}
  passage: {shape: sphere, y: -0.1, z: 1.9873, size: 1.5241}
  mesh: meshes/wall_00.obj
- x: 6.7367
  thickness: 0.3
  appearance: {shade: 0.0837, texture_seed: 1693608205}
  passage: {shape: cube, y: 1.2891, z: 2.1375, size: 1.1971}
  mesh: meshes/wall_01.obj
- x: 11.2338
  thickness: 0.3
  appearance: {shade: 0.6542, texture_seed: 103486560}
  passage: {shape: cube, y: 0.0448, z: 2.7786, size: 1.731}
  mesh: meshes/wall_02.obj
- x: 14.6376
  thickness: 0.3
  appearance: {shade: 0.1791, texture_seed: 1904777890}
  passage: {shape: cube, y: -1.0825, z: 2.0368, size: 1.6645}
  mesh: meshes/wall_03.obj
- x: 18.3786
  thickness: 0.3
  appearance: {shade: 0.597, texture_seed: 1175395195}
  passage: {shape: cube, y: -1.4224, z: 1.4354, size: 1.9216}
  mesh: meshes/wall_04.obj
- x: 23.9982
  thickness: 0.3
  appearance: {shade: 0.2113, texture_seed: 1004213037}
  passage: {shape: cube, y: -0.9234, z: 2.4411, size: 2.183}
  mesh: meshes/wall_05.obj
- x: 28.8344
  thickness: 0.3
  appearance: {shade: 0.8132, texture_seed: 777014342}
  passage: {shape: sphere, y: 1.4362, z: 2.3611, size: 1.7337}
  mesh: meshes/wall_06.obj
- x: 32.2121
  thickness: 0.3
  appearance: {shade: 0.1414, texture_seed: 1876981286}
  passage: {shape: sphere, y: 1.1819, z: 1.4592, size: 1.2976}
  mesh: meshes/wall_07.obj
- x: 38.087
  thickness: 0.3
  appearance: {shade: 0.8397, texture_seed: 4370227}
  passage: {shape: cube, y: -0.5283, z: 1.9567, size: 2.0585}
  mesh: meshes/wall_08.obj
- x: 43.2603
  thickness: 0.3
  appearance: {shade: 0.2905, texture_seed: 432304925}
  passage: {shape: cube, y: 0.3477, z: 1.4087, size: 1.7371}
  mesh: meshes/wall_09.obj
- x: 48.0864
  thickness: 0.3
  appearance: {shade: 0.8521, texture_seed: 2017200719}
  passage: {shape: cube, y: -1.4359, z: 2.2491, size: 1.3163}
  mesh: meshes/wall_10.obj
- x: 51.5572
  thickness: 0.3
  appearance: {shade: 0.1441, texture_seed: 1280159889}
  passage: {shape: cube, y: -0.0041, z: 1.3513, size: 2.1603}
  mesh: meshes/wall_11.obj
- x: 57.4158
  thickness: 0.3
  appearance: {shade: 0.6204, texture_seed: 497772138}
  passage: {shape: cube, y: -0.5031, z: 2.0525, size: 2.1399}
  mesh: meshes/wall_12.obj
