format_version: 1
name: level_156
seed: 5000
corridor: {length: 71.3615, width: 6.0, height: 4.0, shade: 0.6614}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 69.3615
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5967, texture_seed: 490522326}
  passage: {shape: sphere, y: 0.9956, z: 1.868, size: 2.1253}
  mesh: meshes/wall_00.obj
- x: 8.7032
  thickness: 0.3
  appearance: {shade: 0.3349, texture_seed: 161647739}
  passage: {shape: cube, y: 1.1786, z: 1.7076, size: 2.1427}
  mesh: meshes/wall_01.obj
- x: 12.6694
  thickness: 0.3
  appearance: {shade: 0.8795, texture_seed: 800091488}
  passage: {shape: cube, y: -0.2244, z: 1.8084, size: 2.336}
  mesh: meshes/wall_02.obj
- x: 16.1618
  thickness: 0.3
  appearance: {shade: 0.2069, texture_seed: 325878799}
  passage: {shape: sphere, y: 1.2383, z: 2.354, size: 1.6138}
  mesh: meshes/wall_03.obj
- x: 21.9575
  thickness: 0.3
  appearance: {shade: 0.5959, texture_seed: 279321460}
  passage: {shape: cube, y: 0.9332, z: 1.3279, size: 1.4947}
  mesh: meshes/wall_04.obj
- x: 26.4226
  thickness: 0.3
  appearance: {shade: 0.3171, texture_seed: 908025994}
  passage: {shape: cube, y: -1.116, z: 1.3858, size: 2.2256}
  mesh: meshes/wall_05.obj
- x: 31.9779
  thickness: 0.3
  appearance: {shade: 0.6062, texture_seed: 1688297939}
  passage: {shape: cube, y: -0.2701, z: 1.5711, size: 1.2904}
  mesh: meshes/wall_06.obj
- x: 37.061
  thickness: 0.3
  appearance: {shade: 0.3283, texture_seed: 396723251}
  passage: {shape: cube, y: -0.6476, z: 2.0759, size: 2.0804}
  mesh: meshes/wall_07.obj
- x: 42.9985
  thickness: 0.3
  appearance: {shade: 0.8639, texture_seed: 844924087}
  passage: {shape: sphere, y: -1.0786, z: 2.6401, size: 1.9742}
  mesh: meshes/wall_08.obj
- x: 46.4663
  thickness: 0.3
  appearance: {shade: 0.2815, texture_seed: 1327300298}
  passage: {shape: sphere, y: -0.047, z: 1.9139, size: 1.0955}
  mesh: meshes/wall_09.obj
- x: 51.5591
  thickness: 0.3
  appearance: {shade: 0.6874, texture_seed: 601161651}
  passage: {shape: cube, y: -1.3978, z: 1.364, size: 2.0236}
  mesh: meshes/wall_10.obj
- x: 57.3768
  thickness: 0.3
  appearance: {shade: 0.1024, texture_seed: 1353507837}
  passage: {shape: cube, y: -1.3049, z: 1.7398, size: 1.372}
  mesh: meshes/wall_11.obj
- x: 60.7137
  thickness: 0.3
  appearance: {shade: 0.7456, texture_seed: 1867875339}
  passage: {shape: sphere, y: -0.0435, z: 1.4899, size: 1.8208}
  mesh: meshes/wall_12.obj
- x: 63.8375
  thickness: 0.3
  appearance: {shade: 0.2571, texture_seed: 1775015521}
  passage: {shape: sphere, y: 0.4533, z: 2.78, size: 1.6979}
  mesh: meshes/wall_13.obj
- x: 68.8115
  thickness: 0.3
  appearance: {shade: 0.7016, texture_seed: 1262280145}
  passage: {shape: cube, y: 0.8207, z: 2.4992, size: 1.4476}
  mesh: meshes/wall_14.obj
