format_version: 1
name: level_054
seed: 5000
corridor: {length: 9.4911, width: 6.0, height: 4.0, shade: 0.651}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 7.4911
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1284, texture_seed: 1813490409}
  passage: {shape: cube, y: 1.2149, z: 1.9184, size: 1.4968}
  mesh: meshes/wall_00.obj
- x: 6.9411
  thickness: 0.3
  appearance: {shade: 0.7319, texture_seed: 1055375605}
  passage: {shape: sphere, y: -0.9816, z: 2.6535, size: 1.6417}
  mesh: meshes/wall_01.obj
