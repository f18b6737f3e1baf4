format_version: 1
name: level_092
seed: 4000
corridor: {length: 20.8443, width: 6.0, height: 4.0, shade: 0.4899}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.8443
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6104, texture_seed: 1793261969}
  passage: {shape: cube, y: 0.2403, z: 2.2737, size: 2.2813}
  mesh: meshes/wall_00.obj
- x: 7.4667
  thickness: 0.3
  appearance: {shade: 0.3076, texture_seed: 139752042}
  passage: {shape: cube, y: 0.7611, z: 1.9168, size: 2.0927}
  mesh: meshes/wall_01.obj
- x: 10.6123
  thickness: 0.3
  appearance: {shade: 0.8794, texture_seed: 436613481}
  passage: {shape: sphere, y: -0.1244, z: 2.567, size: 2.3958}
  mesh: meshes/wall_02.obj
- x: 13.8202
  thickness: 0.3
  appearance: {shade: 0.1162, texture_seed: 491117518}
  passage: {shape: cube, y: 0.57, z: 2.4629, size: 1.841}
  mesh: meshes/wall_03.obj
- x: 18.2943
  thickness: 0.3
  appearance: {shade: 0.6665, texture_seed: 1475711236}
  passage: {shape: cube, y: 1.0523, z: 2.5734, size: 1.6564}
  mesh: meshes/wall_04.obj
