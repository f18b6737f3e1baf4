format_version: 1
name: level_076
seed: 5000
corridor: {length: 44.7054, width: 6.0, height: 4.0, shade: 0.6198}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 42.7054
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.605, texture_seed: 340926061}
  passage: {shape: cube, y: -1.4891, z: 1.6854, size: 2.1473}
  mesh: meshes/wall_00.obj
- x: 7.1452
  thickness: 0.3
  appearance: {shade: 0.1211, texture_seed: 1633805905}
  passage: {shape: cube, y: 0.4314, z: 2.5184, size: 1.6565}
  mesh: meshes/wall_01.obj
- x: 11.6413
  thickness: 0.3
  appearance: {shade: 0.8372, texture_seed: 1155029299}
  passage: {shape: sphere, y: 1.4634, z: 1.457, size: 1.5976}
  mesh: meshes/wall_02.obj
- x: 16.453
  thickness: 0.3
  appearance: {shade: 0.2281, texture_seed: 736426711}
  passage: {shape: sphere, y: -0.8052, z: 1.8829, size: 1.9291}
  mesh: meshes/wall_03.obj
- x: 20.3864
  thickness: 0.3
  appearance: {shade: 0.8433, texture_seed: 2100354740}
  passage: {shape: cube, y: -0.7675, z: 2.4969, size: 2.2973}
  mesh: meshes/wall_04.obj
- x: 24.2782
  thickness: 0.3
  appearance: {shade: 0.1071, texture_seed: 1519757771}
  passage: {shape: sphere, y: -0.0721, z: 1.522, size: 2.0289}
  mesh: meshes/wall_05.obj
- x: 28.7113
  thickness: 0.3
  appearance: {shade: 0.6698, texture_seed: 2043014618}
  passage: {shape: sphere, y: -0.3266, z: 2.6672, size: 1.1447}
  mesh: meshes/wall_06.obj
- x: 33.5678
  thickness: 0.3
  appearance: {shade: 0.26, texture_seed: 1198973437}
  passage: {shape: sphere, y: -1.1326, z: 2.647, size: 1.9307}
  mesh: meshes/wall_07.obj
- x: 38.3318
  thickness: 0.3
  appearance: {shade: 0.8721, texture_seed: 1705948844}
  passage: {shape: cube, y: -1.4436, z: 2.1593, size: 2.2401}
  mesh: meshes/wall_08.obj
- x: 42.1554
  thickness: 0.3
  appearance: {shade: 0.3296, texture_seed: 294275242}
  passage: {shape: sphere, y: 0.5232, z: 1.7037, size: 1.4678}
  mesh: meshes/wall_09.obj
