format_version: 1
name: level_011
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
  appearance: {shade: 0.1213, texture_seed: 191285428}
  passage: {shape: sphere, y: 1.2732, z: 2.0746, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7039, texture_seed: 1495313117}
  passage: {shape: sphere, y: 0.5113, z: 1.5006, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2135, texture_seed: 17874990}
  passage: {shape: sphere, y: -0.5944, z: 1.5444, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8171, texture_seed: 707340904}
  passage: {shape: sphere, y: -1.2027, z: 1.4648, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2403, texture_seed: 1494695968}
  passage: {shape: sphere, y: -0.0203, z: 1.4536, size: 2.0}
  mesh: meshes/wall_04.obj
