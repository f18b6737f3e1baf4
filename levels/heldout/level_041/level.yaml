format_version: 1
name: level_041
seed: 4000
corridor: {length: 27.6105, width: 6.0, height: 4.0, shade: 0.4465}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 25.6105
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8502, texture_seed: 736285500}
  passage: {shape: sphere, y: -0.9881, z: 2.2052, size: 2.0406}
  mesh: meshes/wall_00.obj
- x: 6.8894
  thickness: 0.3
  appearance: {shade: 0.212, texture_seed: 612696357}
  passage: {shape: sphere, y: -0.2702, z: 2.4091, size: 2.3423}
  mesh: meshes/wall_01.obj
- x: 10.7504
  thickness: 0.3
  appearance: {shade: 0.7774, texture_seed: 1839848074}
  passage: {shape: sphere, y: -1.2224, z: 2.2787, size: 2.3104}
  mesh: meshes/wall_02.obj
- x: 13.8826
  thickness: 0.3
  appearance: {shade: 0.2626, texture_seed: 243123921}
  passage: {shape: cube, y: -0.5353, z: 2.0714, size: 1.9243}
  mesh: meshes/wall_03.obj
- x: 17.632
  thickness: 0.3
  appearance: {shade: 0.8583, texture_seed: 1187575767}
  passage: {shape: cube, y: -0.4273, z: 2.2974, size: 2.2252}
  mesh: meshes/wall_04.obj
- x: 21.4509
  thickness: 0.3
  appearance: {shade: 0.333, texture_seed: 1419379206}
  passage: {shape: sphere, y: -1.1094, z: 2.1215, size: 1.7533}
  mesh: meshes/wall_05.obj
- x: 25.0605
  thickness: 0.3
  appearance: {shade: 0.814, texture_seed: 11132554}
  passage: {shape: sphere, y: -0.5879, z: 2.467, size: 1.8172}
  mesh: meshes/wall_06.obj
