format_version: 1
name: level_000
seed: 5000
corridor: {length: 48.4707, width: 6.0, height: 4.0, shade: 0.6189}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 46.4707
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6367, texture_seed: 43357666}
  passage: {shape: cube, y: -0.4336, z: 2.4861, size: 1.1247}
  mesh: meshes/wall_00.obj
- x: 8.1109
  thickness: 0.3
  appearance: {shade: 0.2988, texture_seed: 1491565459}
  passage: {shape: sphere, y: -1.2463, z: 1.795, size: 2.0093}
  mesh: meshes/wall_01.obj
- x: 11.1233
  thickness: 0.3
  appearance: {shade: 0.8431, texture_seed: 1653000169}
  passage: {shape: sphere, y: 0.9089, z: 2.7714, size: 1.707}
  mesh: meshes/wall_02.obj
- x: 15.5908
  thickness: 0.3
  appearance: {shade: 0.2779, texture_seed: 1397091622}
  passage: {shape: sphere, y: -1.277, z: 2.0765, size: 1.6707}
  mesh: meshes/wall_03.obj
- x: 20.3278
  thickness: 0.3
  appearance: {shade: 0.6971, texture_seed: 763651815}
  passage: {shape: sphere, y: 0.2367, z: 1.8186, size: 2.2323}
  mesh: meshes/wall_04.obj
- x: 24.0429
  thickness: 0.3
  appearance: {shade: 0.2699, texture_seed: 874557312}
  passage: {shape: sphere, y: -0.4376, z: 1.3783, size: 2.1717}
  mesh: meshes/wall_05.obj
- x: 29.0375
  thickness: 0.3
  appearance: {shade: 0.8812, texture_seed: 1646447797}
  passage: {shape: cube, y: 0.8935, z: 1.527, size: 1.3803}
  mesh: meshes/wall_06.obj
- x: 33.8288
  thickness: 0.3
  appearance: {shade: 0.1697, texture_seed: 487395147}
  passage: {shape: sphere, y: 0.1739, z: 1.9842, size: 2.3133}
  mesh: meshes/wall_07.obj
- x: 37.9074
  thickness: 0.3
  appearance: {shade: 0.7979, texture_seed: 2140774486}
  passage: {shape: sphere, y: 0.3406, z: 2.1212, size: 1.3844}
  mesh: meshes/wall_08.obj
- x: 42.6637
  thickness: 0.3
  appearance: {shade: 0.0826, texture_seed: 996480712}
  passage: {shape: cube, y: 1.3445, z: 2.1254, size: 1.5742}
  mesh: meshes/wall_09.obj
- x: 45.9207
  thickness: 0.3
  appearance: {shade: 0.6957, texture_seed: 555533723}
  passage: {shape: cube, y: -1.2134, z: 2.5916, size: 1.8043}
  mesh: meshes/wall_10.obj
