format_version: 1
name: level_011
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
  appearance: {shade: 0.27, texture_seed: 1166852627}
  passage: {shape: cube, y: 0.2181, z: 2.2934, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7665, texture_seed: 166302430}
  passage: {shape: cube, y: -0.4937, z: 1.5986, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1216, texture_seed: 61892725}
  passage: {shape: cube, y: 0.2149, z: 2.1431, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.7185, texture_seed: 888603292}
  passage: {shape: cube, y: 0.6392, z: 2.0357, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2224, texture_seed: 436768530}
  passage: {shape: cube, y: -0.0391, z: 2.7213, size: 2.0}
  mesh: meshes/wall_04.obj
