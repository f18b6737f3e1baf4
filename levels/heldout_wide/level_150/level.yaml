format_version: 1
name: level_150
seed: 5000
corridor: {length: 44.2132, width: 6.0, height: 4.0, shade: 0.4204}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 42.2132
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7401, texture_seed: 1259871733}
  passage: {shape: cube, y: -0.2091, z: 1.8296, size: 1.667}
  mesh: meshes/wall_00.obj
- x: 9.1101
  thickness: 0.3
  appearance: {shade: 0.3276, texture_seed: 1001947307}
  passage: {shape: cube, y: -0.8903, z: 1.3141, size: 1.5046}
  mesh: meshes/wall_01.obj
- x: 13.9059
  thickness: 0.3
  appearance: {shade: 0.8512, texture_seed: 313564571}
  passage: {shape: cube, y: -0.55, z: 2.5348, size: 1.7424}
  mesh: meshes/wall_02.obj
- x: 18.7251
  thickness: 0.3
  appearance: {shade: 0.2567, texture_seed: 467304066}
  passage: {shape: sphere, y: 0.001, z: 2.3323, size: 2.0085}
  mesh: meshes/wall_03.obj
- x: 22.9832
  thickness: 0.3
  appearance: {shade: 0.7366, texture_seed: 1166957090}
  passage: {shape: sphere, y: -1.4608, z: 2.4132, size: 2.0801}
  mesh: meshes/wall_04.obj
- x: 26.7744
  thickness: 0.3
  appearance: {shade: 0.3158, texture_seed: 843194608}
  passage: {shape: cube, y: -0.6528, z: 1.4141, size: 2.1166}
  mesh: meshes/wall_05.obj
- x: 29.8916
  thickness: 0.3
  appearance: {shade: 0.8594, texture_seed: 2132234851}
  passage: {shape: cube, y: -1.4087, z: 2.0886, size: 1.7247}
  mesh: meshes/wall_06.obj
- x: 33.8185
  thickness: 0.3
  appearance: {shade: 0.1346, texture_seed: 500983768}
  passage: {shape: cube, y: -0.0748, z: 2.7431, size: 1.1958}
  mesh: meshes/wall_07.obj
- x: 37.1982
  thickness: 0.3
  appearance: {shade: 0.6215, texture_seed: 1071405442}
  passage: {shape: cube, y: 0.1834, z: 1.8544, size: 2.3444}
  mesh: meshes/wall_08.obj
- x: 41.6632
  thickness: 0.3
  appearance: {shade: 0.1953, texture_seed: 2126683627}
  passage: {shape: sphere, y: -1.2994, z: 1.7331, size: 1.5829}
  mesh: meshes/wall_09.obj
