format_version: 1
name: level_038
seed: 5000
corridor: {length: 39.6992, width: 6.0, height: 4.0, shade: 0.6711}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 37.6992
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7234, texture_seed: 1244218235}
  passage: {shape: sphere, y: -1.2088, z: 1.6559, size: 1.0809}
  mesh: meshes/wall_00.obj
- x: 6.7302
  thickness: 0.3
  appearance: {shade: 0.0982, texture_seed: 623090395}
  passage: {shape: cube, y: -1.3435, z: 1.6968, size: 1.15}
  mesh: meshes/wall_01.obj
- x: 9.8302
  thickness: 0.3
  appearance: {shade: 0.6666, texture_seed: 1464101450}
  passage: {shape: sphere, y: -1.3463, z: 1.642, size: 2.1018}
  mesh: meshes/wall_02.obj
- x: 12.9201
  thickness: 0.3
  appearance: {shade: 0.2753, texture_seed: 94025997}
  passage: {shape: cube, y: 0.1261, z: 1.6385, size: 1.5024}
  mesh: meshes/wall_03.obj
- x: 16.312
  thickness: 0.3
  appearance: {shade: 0.8947, texture_seed: 1525877306}
  passage: {shape: cube, y: -1.0311, z: 2.7379, size: 1.2568}
  mesh: meshes/wall_04.obj
- x: 19.5816
  thickness: 0.3
  appearance: {shade: 0.2577, texture_seed: 713820346}
  passage: {shape: cube, y: 1.1025, z: 2.0955, size: 2.097}
  mesh: meshes/wall_05.obj
- x: 25.3324
  thickness: 0.3
  appearance: {shade: 0.8309, texture_seed: 1156715606}
  passage: {shape: cube, y: 1.348, z: 1.9557, size: 1.0897}
  mesh: meshes/wall_06.obj
- x: 28.5823
  thickness: 0.3
  appearance: {shade: 0.2775, texture_seed: 2130623511}
  passage: {shape: cube, y: 1.4166, z: 2.5289, size: 2.1872}
  mesh: meshes/wall_07.obj
- x: 33.3725
  thickness: 0.3
  appearance: {shade: 0.8494, texture_seed: 674190378}
  passage: {shape: sphere, y: 0.9484, z: 2.4959, size: 2.2931}
  mesh: meshes/wall_08.obj
- x: 37.1492
  thickness: 0.3
  appearance: {shade: 0.3386, texture_seed: 638101435}
  passage: {shape: sphere, y: -0.6708, z: 1.2837, size: 1.4266}
  mesh: meshes/wall_09.obj
