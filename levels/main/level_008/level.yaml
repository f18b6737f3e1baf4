format_version: 1
name: level_008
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
  appearance: {shade: 0.1814, texture_seed: 1520983978}
  passage: {shape: cube, y: 1.4158, z: 2.3743, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6445, texture_seed: 194101091}
  passage: {shape: cube, y: 1.4015, z: 2.2279, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2263, texture_seed: 798009908}
  passage: {shape: cube, y: 1.1182, z: 1.6118, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7761, texture_seed: 1249505277}
  passage: {shape: cube, y: 0.2737, z: 1.9604, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2187, texture_seed: 24524074}
  passage: {shape: cube, y: -0.1451, z: 1.3468, size: 2.0}
  mesh: meshes/wall_04.obj
