format_version: 1
name: level_055
seed: 4000
corridor: {length: 23.9532, width: 6.0, height: 4.0, shade: 0.457}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 21.9532
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.773, texture_seed: 741420526}
  passage: {shape: cube, y: 0.4956, z: 1.6469, size: 2.2458}
  mesh: meshes/wall_00.obj
- x: 8.2026
  thickness: 0.3
  appearance: {shade: 0.2785, texture_seed: 909283665}
  passage: {shape: sphere, y: 0.3486, z: 1.2805, size: 2.1497}
  mesh: meshes/wall_01.obj
- x: 12.7368
  thickness: 0.3
  appearance: {shade: 0.7829, texture_seed: 976270989}
  passage: {shape: cube, y: 0.4397, z: 2.047, size: 1.6361}
  mesh: meshes/wall_02.obj
- x: 17.3821
  thickness: 0.3
  appearance: {shade: 0.2332, texture_seed: 1191911174}
  passage: {shape: sphere, y: 1.2496, z: 1.5199, size: 1.9626}
  mesh: meshes/wall_03.obj
- x: 21.4032
  thickness: 0.3
  appearance: {shade: 0.8999, texture_seed: 349924149}
  passage: {shape: cube, y: 1.0284, z: 1.563, size: 2.1422}
  mesh: meshes/wall_04.obj
