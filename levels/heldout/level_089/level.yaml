format_version: 1
name: level_089
seed: 4000
corridor: {length: 12.3261, width: 6.0, height: 4.0, shade: 0.5696}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 10.3261
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2563, texture_seed: 1349125975}
  passage: {shape: sphere, y: -0.7964, z: 1.758, size: 2.2453}
  mesh: meshes/wall_00.obj
- x: 6.6354
  thickness: 0.3
  appearance: {shade: 0.8555, texture_seed: 1172081972}
  passage: {shape: sphere, y: -0.0049, z: 2.0828, size: 2.366}
  mesh: meshes/wall_01.obj
- x: 9.7761
  thickness: 0.3
  appearance: {shade: 0.1643, texture_seed: 2116049008}
  passage: {shape: cube, y: 0.1296, z: 1.8505, size: 1.9663}
  mesh: meshes/wall_02.obj
