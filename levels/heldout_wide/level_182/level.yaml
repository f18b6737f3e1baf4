format_version: 1
name: level_182
seed: 5000
corridor: {length: 26.3249, width: 6.0, height: 4.0, shade: 0.5646}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.3249
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1907, texture_seed: 808469610}
  passage: {shape: cube, y: 1.2323, z: 2.5379, size: 1.5949}
  mesh: meshes/wall_00.obj
- x: 8.6857
  thickness: 0.3
  appearance: {shade: 0.6308, texture_seed: 761230791}
  passage: {shape: cube, y: 0.4365, z: 1.6471, size: 1.6589}
  mesh: meshes/wall_01.obj
- x: 12.4247
  thickness: 0.3
  appearance: {shade: 0.2446, texture_seed: 1421768486}
  passage: {shape: sphere, y: 0.6181, z: 2.4204, size: 1.5476}
  mesh: meshes/wall_02.obj
- x: 15.8074
  thickness: 0.3
  appearance: {shade: 0.8613, texture_seed: 792374926}
  passage: {shape: cube, y: -1.0007, z: 1.6115, size: 2.2889}
  mesh: meshes/wall_03.obj
- x: 19.1982
  thickness: 0.3
  appearance: {shade: 0.1787, texture_seed: 1305968137}
  passage: {shape: sphere, y: 0.0087, z: 2.0018, size: 2.3894}
  mesh: meshes/wall_04.obj
- x: 23.7749
  thickness: 0.3
  appearance: {shade: 0.8569, texture_seed: 979732824}
  passage: {shape: sphere, y: 0.3135, z: 2.7914, size: 1.1882}
  mesh: meshes/wall_05.obj
