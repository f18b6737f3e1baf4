format_version: 1
name: level_010
seed: 5000
corridor: {length: 49.0744, width: 6.0, height: 4.0, shade: 0.4557}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.0744
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5838, texture_seed: 1266674514}
  passage: {shape: sphere, y: 0.612, z: 1.4872, size: 1.5696}
  mesh: meshes/wall_00.obj
- x: 8.7056
  thickness: 0.3
  appearance: {shade: 0.1286, texture_seed: 613478578}
  passage: {shape: sphere, y: -1.1565, z: 2.4625, size: 1.2035}
  mesh: meshes/wall_01.obj
- x: 11.8856
  thickness: 0.3
  appearance: {shade: 0.8846, texture_seed: 633355834}
  passage: {shape: sphere, y: 0.3982, z: 2.46, size: 1.8817}
  mesh: meshes/wall_02.obj
- x: 17.4185
  thickness: 0.3
  appearance: {shade: 0.1183, texture_seed: 2146589558}
  passage: {shape: cube, y: -1.2129, z: 1.3969, size: 1.4192}
  mesh: meshes/wall_03.obj
- x: 20.8537
  thickness: 0.3
  appearance: {shade: 0.7886, texture_seed: 1925718972}
  passage: {shape: cube, y: 0.7825, z: 1.6214, size: 1.8423}
  mesh: meshes/wall_04.obj
- x: 25.2034
  thickness: 0.3
  appearance: {shade: 0.3217, texture_seed: 1557722207}
  passage: {shape: sphere, y: 0.0493, z: 1.6404, size: 1.1691}
  mesh: meshes/wall_05.obj
- x: 30.3101
  thickness: 0.3
  appearance: {shade: 0.8999, texture_seed: 1167261845}
  passage: {shape: sphere, y: 0.0244, z: 1.5715, size: 2.1953}
  mesh: meshes/wall_06.obj
- x: 33.9279
  thickness: 0.3
  appearance: {shade: 0.1751, texture_seed: 532405510}
  passage: {shape: sphere, y: 0.5062, z: 2.3819, size: 2.3525}
  mesh: meshes/wall_07.obj
- x: 38.3987
  thickness: 0.3
  appearance: {shade: 0.709, texture_seed: 481435786}
  passage: {shape: cube, y: 1.0003, z: 1.5834, size: 1.4374}
  mesh: meshes/wall_08.obj
- x: 41.6863
  thickness: 0.3
  appearance: {shade: 0.2202, texture_seed: 1008231493}
  passage: {shape: cube, y: -0.4131, z: 1.353, size: 1.3007}
  mesh: meshes/wall_09.obj
- x: 46.5244
  thickness: 0.3
  appearance: {shade: 0.5839, texture_seed: 710397517}
  passage: {shape: sphere, y: 0.0129, z: 1.4737, size: 2.217}
  mesh: meshes/wall_10.obj
