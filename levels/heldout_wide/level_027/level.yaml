format_version: 1
name: level_027
seed: 5000
corridor: {length: 26.8481, width: 6.0, height: 4.0, shade: 0.6873}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.8481
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7921, texture_seed: 1223909724}
  passage: {shape: sphere, y: -1.4228, z: 1.7495, size: 1.7835}
  mesh: meshes/wall_00.obj
- x: 9.5369
  thickness: 0.3
  appearance: {shade: 0.2747, texture_seed: 2067283251}
  passage: {shape: sphere, y: -0.9543, z: 2.5344, size: 2.0689}
  mesh: meshes/wall_01.obj
- x: 14.4985
  thickness: 0.3
  appearance: {shade: 0.6349, texture_seed: 1987537195}
  passage: {shape: cube, y: 0.3686, z: 2.7688, size: 1.7704}
  mesh: meshes/wall_02.obj
- x: 20.3354
  thickness: 0.3
  appearance: {shade: 0.3103, texture_seed: 1330793286}
  passage: {shape: sphere, y: 0.9112, z: 1.8731, size: 1.5276}
  mesh: meshes/wall_03.obj
- x: 24.2981
  thickness: 0.3
  appearance: {shade: 0.7728, texture_seed: 1699894578}
  passage: {shape: sphere, y: -0.3203, z: 2.2803, size: 2.2286}
  mesh: meshes/wall_04.obj
