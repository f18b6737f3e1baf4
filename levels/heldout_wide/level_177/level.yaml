format_version: 1
name: level_177
seed: 5000
corridor: {length: 42.7429, width: 6.0, height: 4.0, shade: 0.4794}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 40.7429
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1439, texture_seed: 1614098411}
  passage: {shape: sphere, y: -1.3569, z: 2.6336, size: 1.5183}
  mesh: meshes/wall_00.obj
- x: 9.0534
  thickness: 0.3
  appearance: {shade: 0.7305, texture_seed: 1512761458}
  passage: {shape: sphere, y: -0.9507, z: 2.3734, size: 1.9857}
  mesh: meshes/wall_01.obj
- x: 14.6731
  thickness: 0.3
  appearance: {shade: 0.1628, texture_seed: 480691284}
  passage: {shape: cube, y: 0.8385, z: 1.5482, size: 2.0994}
  mesh: meshes/wall_02.obj
- x: 18.6187
  thickness: 0.3
  appearance: {shade: 0.6734, texture_seed: 1023107076}
  passage: {shape: sphere, y: 0.8436, z: 1.2388, size: 1.8167}
  mesh: meshes/wall_03.obj
- x: 23.9855
  thickness: 0.3
  appearance: {shade: 0.1648, texture_seed: 1467980206}
  passage: {shape: cube, y: -0.2589, z: 1.9569, size: 1.4141}
  mesh: meshes/wall_04.obj
- x: 27.9085
  thickness: 0.3
  appearance: {shade: 0.8208, texture_seed: 1648235859}
  passage: {shape: cube, y: -0.6035, z: 2.3975, size: 1.1474}
  mesh: meshes/wall_05.obj
- x: 31.7653
  thickness: 0.3
  appearance: {shade: 0.1125, texture_seed: 815150446}
  passage: {shape: cube, y: -0.1507, z: 1.4234, size: 1.9401}
  mesh: meshes/wall_06.obj
- x: 37.1309
  thickness: 0.3
  appearance: {shade: 0.7049, texture_seed: 967411940}
  passage: {shape: sphere, y: -1.326, z: 2.6273, size: 1.2074}
  mesh: meshes/wall_07.obj
- x: 40.1929
  thickness: 0.3
  appearance: {shade: 0.1258, texture_seed: 590855243}
  passage: {shape: sphere, y: -1.2494, z: 2.1345, size: 2.1155}
  mesh: meshes/wall_08.obj
