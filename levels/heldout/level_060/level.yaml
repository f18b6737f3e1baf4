format_version: 1
name: level_060
seed: 4000
corridor: {length: 17.7043, width: 6.0, height: 4.0, shade: 0.6456}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.7043
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2836, texture_seed: 677746897}
  passage: {shape: sphere, y: -0.5033, z: 1.3239, size: 2.0024}
  mesh: meshes/wall_00.obj
- x: 8.1671
  thickness: 0.3
  appearance: {shade: 0.8767, texture_seed: 1545335650}
  passage: {shape: cube, y: 0.3472, z: 1.3662, size: 1.9341}
  mesh: meshes/wall_01.obj
- x: 11.2128
  thickness: 0.3
  appearance: {shade: 0.2936, texture_seed: 336784391}
  passage: {shape: sphere, y: 0.7468, z: 1.9061, size: 2.3467}
  mesh: meshes/wall_02.obj
- x: 15.1543
  thickness: 0.3
  appearance: {shade: 0.7884, texture_seed: 33250322}
  passage: {shape: cube, y: 0.9789, z: 2.4322, size: 2.0866}
  mesh: meshes/wall_03.obj
