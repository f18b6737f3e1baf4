format_version: 1
name: level_049
seed: 4000
corridor: {length: 22.5691, width: 6.0, height: 4.0, shade: 0.6145}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.5691
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8296, texture_seed: 1566499862}
  passage: {shape: cube, y: 0.522, z: 1.8289, size: 2.1495}
  mesh: meshes/wall_00.obj
- x: 7.1874
  thickness: 0.3
  appearance: {shade: 0.3342, texture_seed: 1806408784}
  passage: {shape: cube, y: -0.5077, z: 1.5554, size: 2.089}
  mesh: meshes/wall_01.obj
- x: 11.9312
  thickness: 0.3
  appearance: {shade: 0.6491, texture_seed: 1545055783}
  passage: {shape: cube, y: -0.65, z: 2.1925, size: 1.9476}
  mesh: meshes/wall_02.obj
- x: 16.7955
  thickness: 0.3
  appearance: {shade: 0.349, texture_seed: 1509587733}
  passage: {shape: cube, y: -1.3949, z: 2.5523, size: 2.2505}
  mesh: meshes/wall_03.obj
- x: 20.0191
  thickness: 0.3
  appearance: {shade: 0.5869, texture_seed: 947253239}
  passage: {shape: sphere, y: -1.374, z: 2.125, size: 1.628}
  mesh: meshes/wall_04.obj
