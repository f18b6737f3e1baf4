format_version: 1
name: level_011
seed: 5000
corridor: {length: 72.3277, width: 6.0, height: 4.0, shade: 0.6107}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 70.3277
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3388, texture_seed: 706123039}
  passage: {shape: sphere, y: -1.4152, z: 2.3963, size: 1.4539}
  mesh: meshes/wall_00.obj
- x: 7.5743
  thickness: 0.3
  appearance: {shade: 0.6721, texture_seed: 797523753}
  passage: {shape: sphere, y: -1.0128, z: 1.207, size: 1.1136}
  mesh: meshes/wall_01.obj
- x: 12.9546
  thickness: 0.3
  appearance: {shade: 0.2245, texture_seed: 320447897}
  passage: {shape: sphere, y: -0.5229, z: 2.783, size: 1.4367}
  mesh: meshes/wall_02.obj
- x: 17.3298
  thickness: 0.3
  appearance: {shade: 0.7339, texture_seed: 862726507}
  passage: {shape: sphere, y: -0.7158, z: 2.2112, size: 1.6319}
  mesh: meshes/wall_03.obj
- x: 20.9561
  thickness: 0.3
  appearance: {shade: 0.2052, texture_seed: 324862221}
  passage: {shape: cube, y: 0.7668, z: 1.9442, size: 2.0308}
  mesh: meshes/wall_04.obj
- x: 25.8207
  thickness: 0.3
  appearance: {shade: 0.79, texture_seed: 1506602855}
  passage: {shape: cube, y: -0.1754, z: 1.5807, size: 1.4099}
  mesh: meshes/wall_05.obj
- x: 30.5536
  thickness: 0.3
  appearance: {shade: 0.1888, texture_seed: 864578491}
  passage: {shape: sphere, y: 0.743, z: 1.5195, size: 2.3799}
  mesh: meshes/wall_06.obj
- x: 34.5697
  thickness: 0.3
  appearance: {shade: 0.596, texture_seed: 1732430624}
  passage: {shape: cube, y: 0.9419, z: 2.1562, size: 2.1616}
  mesh: meshes/wall_07.obj
- x: 38.1756
  thickness: 0.3
  appearance: {shade: 0.1355, texture_seed: 1438270143}
  passage: {shape: cube, y: -0.8978, z: 1.3049, size: 1.8113}
  mesh: meshes/wall_08.obj
- x: 43.8649
  thickness: 0.3
  appearance: {shade: 0.8713, texture_seed: 1643794868}
  passage: {shape: cube, y: 0.4871, z: 2.0167, size: 1.9307}
  mesh: meshes/wall_09.obj
- x: 47.6537
  thickness: 0.3
  appearance: {shade: 0.0903, texture_seed: 726573604}
  passage: {shape: sphere, y: -0.0875, z: 2.3243, size: 1.313}
  mesh: meshes/wall_10.obj
- x: 53.6329
  thickness: 0.3
  appearance: {shade: 0.6021, texture_seed: 1401149227}
  passage: {shape: sphere, y: -0.4791, z: 2.2665, size: 2.0464}
  mesh: meshes/wall_11.obj
- x: 58.2504
  thickness: 0.3
  appearance: {shade: 0.1612, texture_seed: 1063637256}
  passage: {shape: cube, y: 0.8643, z: 2.0344, size: 1.0924}
  mesh: meshes/wall_12.obj
- x: 63.9298
  thickness: 0.3
  appearance: {shade: 0.6419, texture_seed: 700035355}
  passage: {shape: cube, y: 0.1976, z: 1.7277, size: 1.2033}
  mesh: meshes/wall_13.obj
- x: 69.7777
  thickness: 0.3
  appearance: {shade: 0.3083, texture_seed: 1634417381}
  passage: {shape: sphere, y: -1.0938, z: 2.2164, size: 1.2316}
  mesh: meshes/wall_14.obj
