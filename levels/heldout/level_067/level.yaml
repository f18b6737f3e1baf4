format_version: 1
name: level_067
seed: 4000
corridor: {length: 38.0471, width: 6.0, height: 4.0, shade: 0.5267}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 36.0471
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7757, texture_seed: 708392037}
  passage: {shape: sphere, y: 0.4678, z: 2.3599, size: 1.8599}
  mesh: meshes/wall_00.obj
- x: 8.1228
  thickness: 0.3
  appearance: {shade: 0.2941, texture_seed: 439909728}
  passage: {shape: cube, y: 1.2419, z: 1.6552, size: 2.1465}
  mesh: meshes/wall_01.obj
- x: 13.0504
  thickness: 0.3
  appearance: {shade: 0.642, texture_seed: 87778320}
  passage: {shape: sphere, y: 0.0953, z: 1.9817, size: 2.3339}
  mesh: meshes/wall_02.obj
- x: 17.755
  thickness: 0.3
  appearance: {shade: 0.2978, texture_seed: 2097251402}
  passage: {shape: cube, y: 0.809, z: 2.5038, size: 2.3956}
  mesh: meshes/wall_03.obj
- x: 22.1636
  thickness: 0.3
  appearance: {shade: 0.5876, texture_seed: 299020923}
  passage: {shape: sphere, y: 0.2928, z: 2.5144, size: 2.3211}
  mesh: meshes/wall_04.obj
- x: 25.8792
  thickness: 0.3
  appearance: {shade: 0.1138, texture_seed: 566981383}
  passage: {shape: sphere, y: 0.3547, z: 2.7344, size: 2.1186}
  mesh: meshes/wall_05.obj
- x: 30.8562
  thickness: 0.3
  appearance: {shade: 0.894, texture_seed: 940265093}
  passage: {shape: sphere, y: 1.2653, z: 2.1619, size: 2.1363}
  mesh: meshes/wall_06.obj
- x: 35.4971
  thickness: 0.3
  appearance: {shade: 0.3098, texture_seed: 174157199}
  passage: {shape: sphere, y: 0.9301, z: 1.8591, size: 2.3013}
  mesh: meshes/wall_07.obj
