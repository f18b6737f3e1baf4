format_version: 1
name: level_068
seed: 5000
corridor: {length: 28.8299, width: 6.0, height: 4.0, shade: 0.4289}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.8299
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1481, texture_seed: 32382781}
  passage: {shape: cube, y: -1.3813, z: 2.4485, size: 2.171}
  mesh: meshes/wall_00.obj
- x: 7.9597
  thickness: 0.3
  appearance: {shade: 0.65, texture_seed: 1277553492}
  passage: {shape: sphere, y: -0.994, z: 1.4615, size: 1.2776}
  mesh: meshes/wall_01.obj
- x: 11.6107
  thickness: 0.3
  appearance: {shade: 0.2456, texture_seed: 2059595815}
  passage: {shape: sphere, y: 0.678, z: 1.9272, size: 1.0597}
  mesh: meshes/wall_02.obj
- x: 15.7049
  thickness: 0.3
  appearance: {shade: 0.7396, texture_seed: 1694592442}
  passage: {shape: cube, y: 1.3867, z: 2.4424, size: 2.0502}
  mesh: meshes/wall_03.obj
- x: 21.5578
  thickness: 0.3
  appearance: {shade: 0.0812, texture_seed: 370054122}
  passage: {shape: sphere, y: -0.3357, z: 1.9657, size: 2.3582}
  mesh: meshes/wall_04.obj
- x: 26.2799
  thickness: 0.3
  appearance: {shade: 0.6857, texture_seed: 1574417217}
  passage: {shape: cube, y: -0.0161, z: 2.6255, size: 1.1616}
  mesh: meshes/wall_05.obj
