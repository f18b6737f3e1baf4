format_version: 1
name: level_002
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
  appearance: {shade: 0.319, texture_seed: 365788555}
  passage: {shape: cube, y: 1.2384, z: 1.7339, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7805, texture_seed: 1828786470}
  passage: {shape: cube, y: 0.0687, z: 1.6208, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2981, texture_seed: 265047282}
  passage: {shape: cube, y: 1.1636, z: 1.9714, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6498, texture_seed: 617699339}
  passage: {shape: cube, y: 1.4365, z: 1.8337, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2141, texture_seed: 1761416939}
  passage: {shape: cube, y: 0.3168, z: 1.5281, size: 2.0}
  mesh: meshes/wall_04.obj
