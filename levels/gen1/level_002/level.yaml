format_version: 1
name: level_002
seed: 2000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1621, texture_seed: 609868946}
  passage: {shape: cube, y: -1.1047, z: 2.533, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6412, texture_seed: 1447342739}
  passage: {shape: cube, y: -0.4688, z: 2.7455, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2789, texture_seed: 1831879051}
  passage: {shape: cube, y: -0.8016, z: 2.3678, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7363, texture_seed: 1387436776}
  passage: {shape: cube, y: -0.1384, z: 1.8095, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1984, texture_seed: 1394026675}
  passage: {shape: cube, y: 1.0355, z: 1.3234, size: 2.0}
  mesh: meshes/wall_04.obj
