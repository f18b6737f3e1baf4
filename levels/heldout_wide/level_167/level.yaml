format_version: 1
name: level_167
seed: 5000
corridor: {length: 25.5033, width: 6.0, height: 4.0, shade: 0.6634}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.5033
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2117, texture_seed: 1273006364}
  passage: {shape: sphere, y: 1.4902, z: 2.0941, size: 1.2827}
  mesh: meshes/wall_00.obj
- x: 7.7416
  thickness: 0.3
  appearance: {shade: 0.6308, texture_seed: 1285368022}
  passage: {shape: cube, y: -0.9725, z: 2.2576, size: 1.4797}
  mesh: meshes/wall_01.obj
- x: 11.2682
  thickness: 0.3
  appearance: {shade: 0.1638, texture_seed: 121876425}
  passage: {shape: sphere, y: -0.8887, z: 1.2115, size: 1.571}
  mesh: meshes/wall_02.obj
- x: 15.9313
  thickness: 0.3
  appearance: {shade: 0.7165, texture_seed: 1611840738}
  passage: {shape: sphere, y: 0.4121, z: 1.4267, size: 1.3392}
  mesh: meshes/wall_03.obj
- x: 19.5626
  thickness: 0.3
  appearance: {shade: 0.0869, texture_seed: 290079982}
  passage: {shape: sphere, y: 0.9848, z: 1.9683, size: 2.1092}
  mesh: meshes/wall_04.obj
- x: 22.9533
  thickness: 0.3
  appearance: {shade: 0.5997, texture_seed: 264226895}
  passage: {shape: cube, y: 0.7059, z: 2.772, size: 1.8168}
  mesh: meshes/wall_05.obj
