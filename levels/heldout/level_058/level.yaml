format_version: 1
name: level_058
seed: 4000
corridor: {length: 15.4366, width: 6.0, height: 4.0, shade: 0.5476}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 13.4366
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8171, texture_seed: 1804498965}
  passage: {shape: cube, y: -0.0318, z: 2.4561, size: 1.8815}
  mesh: meshes/wall_00.obj
- x: 8.0252
  thickness: 0.3
  appearance: {shade: 0.1037, texture_seed: 1515581550}
  passage: {shape: cube, y: -0.5924, z: 2.4712, size: 2.3686}
  mesh: meshes/wall_01.obj
- x: 12.8866
  thickness: 0.3
  appearance: {shade: 0.7486, texture_seed: 86998342}
  passage: {shape: sphere, y: -0.205, z: 2.3291, size: 2.3221}
  mesh: meshes/wall_02.obj
