format_version: 1
name: level_144
seed: 5000
corridor: {length: 65.0806, width: 6.0, height: 4.0, shade: 0.5368}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.0806
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5943, texture_seed: 1912706252}
  passage: {shape: cube, y: -0.0706, z: 1.4485, size: 2.23}
  mesh: meshes/wall_00.obj
- x: 9.4626
  thickness: 0.3
  appearance: {shade: 0.3514, texture_seed: 1746156702}
  passage: {shape: sphere, y: 0.6344, z: 1.8505, size: 2.3972}
  mesh: meshes/wall_01.obj
- x: 12.7215
  thickness: 0.3
  appearance: {shade: 0.6192, texture_seed: 62479722}
  passage: {shape: sphere, y: -0.951, z: 1.5578, size: 1.4074}
  mesh: meshes/wall_02.obj
- x: 17.5941
  thickness: 0.3
  appearance: {shade: 0.2303, texture_seed: 2039097108}
  passage: {shape: sphere, y: 1.3225, z: 2.7223, size: 1.0818}
  mesh: meshes/wall_03.obj
- x: 23.544
  thickness: 0.3
  appearance: {shade: 0.6007, texture_seed: 218533002}
  passage: {shape: cube, y: -0.2661, z: 2.5482, size: 2.2265}
  mesh: meshes/wall_04.obj
- x: 28.2856
  thickness: 0.3
  appearance: {shade: 0.2549, texture_seed: 2096566249}
  passage: {shape: cube, y: 0.0999, z: 2.304, size: 1.7696}
  mesh: meshes/wall_05.obj
- x: 33.4129
  thickness: 0.3
  appearance: {shade: 0.6627, texture_seed: 1406928560}
  passage: {shape: sphere, y: -1.342, z: 2.3804, size: 2.2986}
  mesh: meshes/wall_06.obj
- x: 38.2159
  thickness: 0.3
  appearance: {shade: 0.3025, texture_seed: 1208170703}
  passage: {shape: cube, y: -0.3721, z: 1.2664, size: 1.6518}
  mesh: meshes/wall_07.obj
- x: 41.524
  thickness: 0.3
  appearance: {shade: 0.8019, texture_seed: 1125665019}
  passage: {shape: sphere, y: -1.1641, z: 2.2964, size: 1.9819}
  mesh: meshes/wall_08.obj
- x: 46.8586
  thickness: 0.3
  appearance: {shade: 0.088, texture_seed: 1977209060}
  passage: {shape: cube, y: -0.5151, z: 1.6529, size: 2.2464}
  mesh: meshes/wall_09.obj
- x: 50.5225
  thickness: 0.3
  appearance: {shade: 0.5829, texture_seed: 355668792}
  passage: {shape: cube, y: -0.2419, z: 1.9532, size: 1.3802}
  mesh: meshes/wall_10.obj
- x: 54.8121
  thickness: 0.3
  appearance: {shade: 0.2839, texture_seed: 667523428}
  passage: {shape: cube, y: -1.2658, z: 2.6449, size: 2.2694}
  mesh: meshes/wall_11.obj
- x: 58.8494
  thickness: 0.3
  appearance: {shade: 0.8236, texture_seed: 1997547840}
  passage: {shape: sphere, y: 0.9573, z: 1.3135, size: 1.5409}
  mesh: meshes/wall_12.obj
- x: 62.5306
  thickness: 0.3
  appearance: {shade: 0.1617, texture_seed: 1284699940}
  passage: {shape: cube, y: -0.3117, z: 1.5, size: 2.1568}
  mesh: meshes/wall_13.obj
