format_version: 1
name: level_013
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2986, texture_seed: 881126600}
  passage: {shape: cube, y: -0.6454, z: 1.647, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7169, texture_seed: 1774210839}
  passage: {shape: cube, y: -0.6112, z: 2.3797, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1294, texture_seed: 1665353503}
  passage: {shape: cube, y: -0.4683, z: 2.7493, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6762, texture_seed: 1956322055}
  passage: {shape: cube, y: 0.6715, z: 2.4816, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1485, texture_seed: 1490376972}
  passage: {shape: cube, y: 0.6786, z: 2.1214, size: 2.0}
  mesh: meshes/wall_04.obj
