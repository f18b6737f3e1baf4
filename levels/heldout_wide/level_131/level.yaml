format_version: 1
name: level_131
seed: 5000
corridor: {length: 25.9463, width: 6.0, height: 4.0, shade: 0.6986}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.9463
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7136, texture_seed: 624821749}
  passage: {shape: cube, y: 1.034, z: 2.2666, size: 1.9404}
  mesh: meshes/wall_00.obj
- x: 7.0684
  thickness: 0.3
  appearance: {shade: 0.2341, texture_seed: 1321711307}
  passage: {shape: sphere, y: -1.0875, z: 2.5422, size: 1.1905}
  mesh: meshes/wall_01.obj
- x: 12.6518
  thickness: 0.3
  appearance: {shade: 0.7923, texture_seed: 2024132909}
  passage: {shape: cube, y: -0.9438, z: 2.3571, size: 2.2284}
  mesh: meshes/wall_02.obj
- x: 16.1198
  thickness: 0.3
  appearance: {shade: 0.3589, texture_seed: 262592777}
  passage: {shape: sphere, y: -1.4158, z: 2.1766, size: 1.5416}
  mesh: meshes/wall_03.obj
- x: 20.1933
  thickness: 0.3
  appearance: {shade: 0.6539, texture_seed: 1056860929}
  passage: {shape: cube, y: -0.3236, z: 2.1168, size: 1.3849}
  mesh: meshes/wall_04.obj
- x: 23.3963
  thickness: 0.3
  appearance: {shade: 0.154, texture_seed: 892010320}
  passage: {shape: cube, y: -1.4672, z: 2.0455, size: 2.1502}
  mesh: meshes/wall_05.obj
