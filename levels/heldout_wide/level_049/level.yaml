format_version: 1
name: level_049
seed: 5000
corridor: {length: 61.8876, width: 6.0, height: 4.0, shade: 0.6555}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 59.8876
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1849, texture_seed: 976402558}
  passage: {shape: cube, y: -0.2528, z: 1.3665, size: 1.5056}
  mesh: meshes/wall_00.obj
- x: 8.6544
  thickness: 0.3
  appearance: {shade: 0.8616, texture_seed: 1219294630}
  passage: {shape: sphere, y: -0.8353, z: 1.4363, size: 1.618}
  mesh: meshes/wall_01.obj
- x: 13.4806
  thickness: 0.3
  appearance: {shade: 0.2135, texture_seed: 444736734}
  passage: {shape: cube, y: 1.12, z: 1.7463, size: 1.2027}
  mesh: meshes/wall_02.obj
- x: 18.3735
  thickness: 0.3
  appearance: {shade: 0.7178, texture_seed: 329372819}
  passage: {shape: sphere, y: 1.345, z: 2.365, size: 1.7446}
  mesh: meshes/wall_03.obj
- x: 23.1561
  thickness: 0.3
  appearance: {shade: 0.1293, texture_seed: 377424287}
  passage: {shape: cube, y: 0.1712, z: 2.2319, size: 1.3261}
  mesh: meshes/wall_04.obj
- x: 27.6162
  thickness: 0.3
  appearance: {shade: 0.7267, texture_seed: 1594664670}
  passage: {shape: cube, y: -1.0283, z: 1.3345, size: 1.136}
  mesh: meshes/wall_05.obj
- x: 32.8934
  thickness: 0.3
  appearance: {shade: 0.1973, texture_seed: 1022135790}
  passage: {shape: cube, y: 0.8407, z: 2.5259, size: 1.6097}
  mesh: meshes/wall_06.obj
- x: 37.6669
  thickness: 0.3
  appearance: {shade: 0.7988, texture_seed: 146806988}
  passage: {shape: cube, y: -0.6441, z: 1.6057, size: 2.1803}
  mesh: meshes/wall_07.obj
- x: 41.0661
  thickness: 0.3
  appearance: {shade: 0.1336, texture_seed: 2061657847}
  passage: {shape: cube, y: -0.4966, z: 1.2778, size: 1.3709}
  mesh: meshes/wall_08.obj
- x: 46.3091
  thickness: 0.3
  appearance: {shade: 0.7908, texture_seed: 416687201}
  passage: {shape: sphere, y: -0.4649, z: 2.4201, size: 1.898}
  mesh: meshes/wall_09.obj
- x: 50.547
  thickness: 0.3
  appearance: {shade: 0.242, texture_seed: 2138963025}
  passage: {shape: cube, y: -0.9419, z: 1.5886, size: 1.299}
  mesh: meshes/wall_10.obj
- x: 55.1698
  thickness: 0.3
  appearance: {shade: 0.6723, texture_seed: 293540058}
  passage: {shape: sphere, y: 0.6779, z: 2.1448, size: 1.2374}
  mesh: meshes/wall_11.obj
- x: 59.3376
  thickness: 0.3
  appearance: {shade: 0.1048, texture_seed: 1145095353}
  passage: {shape: sphere, y: -0.4373, z: 2.126, size: 2.2476}
  mesh: meshes/wall_12.obj
