format_version: 1
name: level_030
seed: 5000
corridor: {length: 11.0591, width: 6.0, height: 4.0, shade: 0.6662}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 9.0591
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6819, texture_seed: 203703785}
  passage: {shape: sphere, y: -0.4615, z: 1.4869, size: 1.1017}
  mesh: meshes/wall_00.obj
- x: 8.5091
  thickness: 0.3
  appearance: {shade: 0.1373, texture_seed: 1576867010}
  passage: {shape: cube, y: -0.0331, z: 2.6218, size: 2.3408}
  mesh: meshes/wall_01.obj
