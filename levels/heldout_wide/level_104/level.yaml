format_version: 1
name: level_104
seed: 5000
corridor: {length: 24.485, width: 6.0, height: 4.0, shade: 0.514}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 22.485
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1553, texture_seed: 2017561947}
  passage: {shape: sphere, y: 1.0529, z: 1.7078, size: 2.3494}
  mesh: meshes/wall_00.obj
- x: 7.3602
  thickness: 0.3
  appearance: {shade: 0.6196, texture_seed: 470326843}
  passage: {shape: sphere, y: 1.366, z: 2.3289, size: 2.3687}
  mesh: meshes/wall_01.obj
- x: 10.481
  thickness: 0.3
  appearance: {shade: 0.2324, texture_seed: 2138620624}
  passage: {shape: cube, y: -0.2453, z: 1.4621, size: 1.9008}
  mesh: meshes/wall_02.obj
- x: 16.4058
  thickness: 0.3
  appearance: {shade: 0.6509, texture_seed: 471332965}
  passage: {shape: sphere, y: -0.1521, z: 1.5424, size: 1.6275}
  mesh: meshes/wall_03.obj
- x: 21.935
  thickness: 0.3
  appearance: {shade: 0.2085, texture_seed: 1853829405}
  passage: {shape: cube, y: 0.7769, z: 1.7627, size: 2.2209}
  mesh: meshes/wall_04.obj
