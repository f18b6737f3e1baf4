format_version: 1
name: level_052
seed: 5000
corridor: {length: 26.3081, width: 6.0, height: 4.0, shade: 0.4465}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.3081
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6168, texture_seed: 571654014}
  passage: {shape: sphere, y: -0.693, z: 1.5186, size: 1.7837}
  mesh: meshes/wall_00.obj
- x: 9.3448
  thickness: 0.3
  appearance: {shade: 0.288, texture_seed: 1781992455}
  passage: {shape: cube, y: 1.2228, z: 2.4007, size: 1.5377}
  mesh: meshes/wall_01.obj
- x: 14.3717
  thickness: 0.3
  appearance: {shade: 0.8091, texture_seed: 579347847}
  passage: {shape: sphere, y: -0.9849, z: 1.6779, size: 1.5584}
  mesh: meshes/wall_02.obj
- x: 19.0387
  thickness: 0.3
  appearance: {shade: 0.2416, texture_seed: 1248168858}
  passage: {shape: sphere, y: -0.6463, z: 2.4601, size: 2.0572}
  mesh: meshes/wall_03.obj
- x: 23.7581
  thickness: 0.3
  appearance: {shade: 0.6582, texture_seed: 1153739986}
  passage: {shape: cube, y: 0.6423, z: 2.4606, size: 1.0777}
  mesh: meshes/wall_04.obj
