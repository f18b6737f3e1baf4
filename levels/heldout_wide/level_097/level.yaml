format_version: 1
name: level_097
seed: 5000
corridor: {length: 16.9514, width: 6.0, height: 4.0, shade: 0.6425}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 14.9514
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8647, texture_seed: 828472930}
  passage: {shape: cube, y: 0.3265, z: 2.2296, size: 1.6181}
  mesh: meshes/wall_00.obj
- x: 6.6261
  thickness: 0.3
  appearance: {shade: 0.1648, texture_seed: 1739629603}
  passage: {shape: sphere, y: 0.7511, z: 1.5453, size: 1.2857}
  mesh: meshes/wall_01.obj
- x: 9.9543
  thickness: 0.3
  appearance: {shade: 0.7461, texture_seed: 1261154763}
  passage: {shape: sphere, y: -0.7318, z: 1.6464, size: 1.2855}
  mesh: meshes/wall_02.obj
- x: 14.4014
  thickness: 0.3
  appearance: {shade: 0.1676, texture_seed: 569166711}
  passage: {shape: cube, y: -0.6803, z: 1.4456, size: 1.3183}
  mesh: meshes/wall_03.obj
