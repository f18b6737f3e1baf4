format_version: 1
name: level_189
seed: 5000
corridor: {length: 41.9848, width: 6.0, height: 4.0, shade: 0.5922}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 39.9848
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6578, texture_seed: 1490858478}
  passage: {shape: cube, y: -0.3307, z: 2.5484, size: 1.6352}
  mesh: meshes/wall_00.obj
- x: 7.3376
  thickness: 0.3
  appearance: {shade: 0.3288, texture_seed: 1348048141}
  passage: {shape: sphere, y: 0.1127, z: 2.0144, size: 1.6119}
  mesh: meshes/wall_01.obj
- x: 11.8902
  thickness: 0.3
  appearance: {shade: 0.768, texture_seed: 1835044429}
  passage: {shape: cube, y: 1.0012, z: 2.4339, size: 1.995}
  mesh: meshes/wall_02.obj
- x: 15.7171
  thickness: 0.3
  appearance: {shade: 0.1801, texture_seed: 1910945647}
  passage: {shape: cube, y: 0.4195, z: 1.455, size: 2.2273}
  mesh: meshes/wall_03.obj
- x: 21.351
  thickness: 0.3
  appearance: {shade: 0.805, texture_seed: 1122369659}
  passage: {shape: cube, y: 0.7727, z: 2.6877, size: 1.1462}
  mesh: meshes/wall_04.obj
- x: 26.906
  thickness: 0.3
  appearance: {shade: 0.0811, texture_seed: 1495844177}
  passage: {shape: sphere, y: 0.07, z: 1.2937, size: 2.0478}
  mesh: meshes/wall_05.obj
- x: 30.9971
  thickness: 0.3
  appearance: {shade: 0.8458, texture_seed: 740247596}
  passage: {shape: sphere, y: 0.0928, z: 1.5233, size: 1.8459}
  mesh: meshes/wall_06.obj
- x: 35.5649
  thickness: 0.3
  appearance: {shade: 0.1543, texture_seed: 1176455394}
  passage: {shape: sphere, y: 0.8316, z: 1.7423, size: 1.4403}
  mesh: meshes/wall_07.obj
- x: 39.4348
  thickness: 0.3
  appearance: {shade: 0.8948, texture_seed: 4458321}
  passage: {shape: cube, y: -0.8833, z: 1.5591, size: 1.1033}
  mesh: meshes/wall_08.obj
