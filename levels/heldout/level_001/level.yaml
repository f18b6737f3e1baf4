format_version: 1
name: level_001
seed: 4000
corridor: {length: 35.1161, width: 6.0, height: 4.0, shade: 0.6766}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.1161
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1631, texture_seed: 1764561204}
  passage: {shape: cube, y: -0.1971, z: 1.8873, size: 2.0853}
  mesh: meshes/wall_00.obj
- x: 7.7842
  thickness: 0.3
  appearance: {shade: 0.7833, texture_seed: 606140788}
  passage: {shape: cube, y: -0.6063, z: 1.6292, size: 2.1513}
  mesh: meshes/wall_01.obj
- x: 12.0311
  thickness: 0.3
  appearance: {shade: 0.1496, texture_seed: 1263065742}
  passage: {shape: sphere, y: -0.6876, z: 2.141, size: 1.8853}
  mesh: meshes/wall_02.obj
- x: 16.9667
  thickness: 0.3
  appearance: {shade: 0.8838, texture_seed: 2135172943}
  passage: {shape: sphere, y: -1.0832, z: 1.5172, size: 2.3175}
  mesh: meshes/wall_03.obj
- x: 20.2381
  thickness: 0.3
  appearance: {shade: 0.2613, texture_seed: 2134670093}
  passage: {shape: sphere, y: -1.15, z: 1.2322, size: 1.974}
  mesh: meshes/wall_04.obj
- x: 23.3458
  thickness: 0.3
  appearance: {shade: 0.7644, texture_seed: 623240093}
  passage: {shape: cube, y: -0.4923, z: 1.3134, size: 1.6216}
  mesh: meshes/wall_05.obj
- x: 27.9199
  thickness: 0.3
  appearance: {shade: 0.3072, texture_seed: 1130935167}
  passage: {shape: sphere, y: -0.9166, z: 2.0858, size: 2.2983}
  mesh: meshes/wall_06.obj
- x: 32.5661
  thickness: 0.3
  appearance: {shade: 0.8948, texture_seed: 2132491473}
  passage: {shape: cube, y: -0.8122, z: 2.1905, size: 1.6494}
  mesh: meshes/wall_07.obj
