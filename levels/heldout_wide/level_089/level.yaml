format_version: 1
name: level_089
seed: 5000
corridor: {length: 11.3755, width: 6.0, height: 4.0, shade: 0.5017}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 9.3755
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1049, texture_seed: 118561425}
  passage: {shape: sphere, y: 0.8381, z: 1.9803, size: 1.4032}
  mesh: meshes/wall_00.obj
- x: 8.8255
  thickness: 0.3
  appearance: {shade: 0.6129, texture_seed: 1164347297}
  passage: {shape: sphere, y: 0.064, z: 2.6499, size: 1.1668}
  mesh: meshes/wall_01.obj
