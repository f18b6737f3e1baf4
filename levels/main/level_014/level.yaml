format_version: 1
name: level_014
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
  appearance: {shade: 0.2153, texture_seed: 1439463690}
  passage: {shape: cube, y: -1.1692, z: 1.6823, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8471, texture_seed: 1780981009}
  passage: {shape: cube, y: -0.2933, z: 1.4308, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.192, texture_seed: 1549740196}
  passage: {shape: cube, y: -0.9974, z: 1.9353, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8224, texture_seed: 1952845685}
  passage: {shape: cube, y: -1.3896, z: 2.6008, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1725, texture_seed: 901358394}
  passage: {shape: cube, y: -0.8909, z: 2.3802, size: 2.0}
  mesh: meshes/wall_04.obj
