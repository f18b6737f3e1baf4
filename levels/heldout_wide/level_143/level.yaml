format_version: 1
name: level_143
seed: 5000
corridor: {length: 48.7109, width: 6.0, height: 4.0, shade: 0.5358}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 46.7109
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8105, texture_seed: 1700540134}
  passage: {shape: sphere, y: -0.6288, z: 1.477, size: 2.2943}
  mesh: meshes/wall_00.obj
- x: 8.6551
  thickness: 0.3
  appearance: {shade: 0.1827, texture_seed: 1036648791}
  passage: {shape: sphere, y: -1.32, z: 1.6255, size: 1.4173}
  mesh: meshes/wall_01.obj
- x: 14.2837
  thickness: 0.3
  appearance: {shade: 0.6813, texture_seed: 557182094}
  passage: {shape: sphere, y: 0.8542, z: 2.3453, size: 1.871}
  mesh: meshes/wall_02.obj
- x: 17.4813
  thickness: 0.3
  appearance: {shade: 0.1526, texture_seed: 192518269}
  passage: {shape: sphere, y: 0.7845, z: 1.6337, size: 1.3141}
  mesh: meshes/wall_03.obj
- x: 21.2247
  thickness: 0.3
  appearance: {shade: 0.5998, texture_seed: 1234833823}
  passage: {shape: cube, y: -1.0041, z: 2.5895, size: 1.1993}
  mesh: meshes/wall_04.obj
- x: 26.6144
  thickness: 0.3
  appearance: {shade: 0.1677, texture_seed: 536253818}
  passage: {shape: sphere, y: -1.1563, z: 1.7935, size: 1.7675}
  mesh: meshes/wall_05.obj
- x: 30.1204
  thickness: 0.3
  appearance: {shade: 0.6325, texture_seed: 121829071}
  passage: {shape: sphere, y: 1.3614, z: 1.9691, size: 1.1602}
  mesh: meshes/wall_06.obj
- x: 33.8481
  thickness: 0.3
  appearance: {shade: 0.0928, texture_seed: 208013020}
  passage: {shape: cube, y: -0.7384, z: 2.3213, size: 1.1054}
  mesh: meshes/wall_07.obj
- x: 37.0056
  thickness: 0.3
  appearance: {shade: 0.8819, texture_seed: 901345561}
  passage: {shape: sphere, y: 0.2453, z: 2.4922, size: 1.3949}
  mesh: meshes/wall_08.obj
- x: 41.7069
  thickness: 0.3
  appearance: {shade: 0.2505, texture_seed: 513579047}
  passage: {shape: cube, y: 0.7242, z: 1.8804, size: 1.9972}
  mesh: meshes/wall_09.obj
- x: 46.1609
  thickness: 0.3
  appearance: {shade: 0.7882, texture_seed: 996056565}
  passage: {shape: sphere, y: 1.0633, z: 1.7993, size: 1.6943}
  mesh: meshes/wall_10.obj
