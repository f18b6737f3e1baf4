format_version: 1
name: level_097
seed: 4000
corridor: {length: 12.829, width: 6.0, height: 4.0, shade: 0.6001}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 10.829
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2969, texture_seed: 1975592854}
  passage: {shape: cube, y: 0.0067, z: 2.5442, size: 2.2452}
  mesh: meshes/wall_00.obj
- x: 6.9142
  thickness: 0.3
  appearance: {shade: 0.7574, texture_seed: 1194569150}
  passage: {shape: cube, y: -0.0262, z: 2.3966, size: 1.7469}
  mesh: meshes/wall_01.obj
- x: 10.279
  thickness: 0.3
  appearance: {shade: 0.2756, texture_seed: 82630943}
  passage: {shape: cube, y: -1.0028, z: 2.1485, size: 1.9576}
  mesh: meshes/wall_02.obj
