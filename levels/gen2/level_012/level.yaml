format_version: 1
name: level_012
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
  appearance: {shade: 0.2542, texture_seed: 1533056679}
  passage: {shape: sphere, y: 0.1638, z: 2.7847, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6335, texture_seed: 261564414}
  passage: {shape: sphere, y: -0.5549, z: 2.4544, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1753, texture_seed: 1470990800}
  passage: {shape: sphere, y: -0.8856, z: 2.4847, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6721, texture_seed: 897205424}
  passage: {shape: sphere, y: -0.6718, z: 1.9589, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2457, texture_seed: 1909027106}
  passage: {shape: sphere, y: -0.4832, z: 2.7258, size: 2.0}
  mesh: meshes/wall_04.obj
