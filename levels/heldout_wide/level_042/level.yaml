format_version: 1
name: level_042
seed: 5000
corridor: {length: 56.412, width: 6.0, height: 4.0, shade: 0.6776}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 54.412
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2212, texture_seed: 1805559862}
  passage: {shape: cube, y: -0.8853, z: 1.9651, size: 2.0196}
  mesh: meshes/wall_00.obj
- x: 8.7849
  thickness: 0.3
  appearance: {shade: 0.6737, texture_seed: 1194002570}
  passage: {shape: sphere, y: -0.7166, z: 1.3227, size: 2.1925}
  mesh: meshes/wall_01.obj
- x: 12.4157
  thickness: 0.3
  appearance: {shade: 0.2477, texture_seed: 24029687}
  passage: {shape: cube, y: 0.3612, z: 1.6283, size: 1.3773}
  mesh: meshes/wall_02.obj
- x: 16.2014
  thickness: 0.3
  appearance: {shade: 0.6095, texture_seed: 2101161362}
  passage: {shape: sphere, y: -0.9494, z: 1.9153, size: 1.8201}
  mesh: meshes/wall_03.obj
- x: 20.1912
  thickness: 0.3
  appearance: {shade: 0.1751, texture_seed: 317054030}
  passage: {shape: sphere, y: 1.0903, z: 2.3728, size: 1.0793}
  mesh: meshes/wall_04.obj
- x: 23.5367
  thickness: 0.3
  appearance: {shade: 0.8143, texture_seed: 1737641946}
  passage: {shape: cube, y: -0.9769, z: 1.6723, size: 1.345}
  mesh: meshes/wall_05.obj
- x: 27.3569
  thickness: 0.3
  appearance: {shade: 0.1197, texture_seed: 328761873}
  passage: {shape: sphere, y: 1.4152, z: 1.7014, size: 1.2456}
  mesh: meshes/wall_06.obj
- x: 31.6412
  thickness: 0.3
  appearance: {shade: 0.7933, texture_seed: 1265131044}
  passage: {shape: sphere, y: -1.028, z: 1.7659, size: 1.8892}
  mesh: meshes/wall_07.obj
- x: 35.076
  thickness: 0.3
  appearance: {shade: 0.2398, texture_seed: 142169599}
  passage: {shape: cube, y: -0.7075, z: 2.5736, size: 1.2155}
  mesh: meshes/wall_08.obj
- x: 38.4284
  thickness: 0.3
  appearance: {shade: 0.7201, texture_seed: 1418517173}
  passage: {shape: sphere, y: -1.0975, z: 1.6174, size: 1.47}
  mesh: meshes/wall_09.obj
- x: 43.1611
  thickness: 0.3
  appearance: {shade: 0.141, texture_seed: 721974206}
  passage: {shape: cube, y: 1.0688, z: 2.6284, size: 1.0668}
  mesh: meshes/wall_10.obj
- x: 46.6624
  thickness: 0.3
  appearance: {shade: 0.7126, texture_seed: 317791804}
  passage: {shape: cube, y: 0.2473, z: 2.0161, size: 2.2356}
  mesh: meshes/wall_11.obj
- x: 50.6434
  thickness: 0.3
  appearance: {shade: 0.1641, texture_seed: 200279285}
  passage: {shape: cube, y: 0.5399, z: 1.665, size: 2.3715}
  mesh: meshes/wall_12.obj
- x: 53.862
  thickness: 0.3
  appearance: {shade: 0.6485, texture_seed: 492600746}
  passage: {shape: cube, y: -0.0314, z: 1.4633, size: 1.4751}
  mesh: meshes/wall_13.obj
