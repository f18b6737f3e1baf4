format_version: 1
name: level_019
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1837, texture_seed: 1472600145}
  passage: {shape: cube, y: -0.3924, z: 1.261, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8452, texture_seed: 169325402}
  passage: {shape: cube, y: 0.0081, z: 1.5927, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2079, texture_seed: 432635401}
  passage: {shape: cube, y: -0.6486, z: 2.3247, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7158, texture_seed: 1201360770}
  passage: {shape: cube, y: -0.8456, z: 2.0443, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.209, texture_seed: 1698432452}
  passage: {shape: cube, y: -0.4952, z: 2.529, size: 2.0}
  mesh: meshes/wall_04.obj
