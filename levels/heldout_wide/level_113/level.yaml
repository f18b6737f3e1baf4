format_version: 1
name: level_113
seed: 5000
corridor: {length: 28.3724, width: 6.0, height: 4.0, shade: 0.4077}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.3724
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7445, texture_seed: 1303710177}
  passage: {shape: sphere, y: 0.3058, z: 2.5388, size: 1.6916}
  mesh: meshes/wall_00.obj
- x: 9.1781
  thickness: 0.3
  appearance: {shade: 0.0851, texture_seed: 851744640}
  passage: {shape: cube, y: 1.0281, z: 1.7521, size: 1.8101}
  mesh: meshes/wall_01.obj
- x: 12.5395
  thickness: 0.3
  appearance: {shade: 0.791, texture_seed: 1450531838}
  passage: {shape: sphere, y: -0.9549, z: 1.4487, size: 1.2958}
  mesh: meshes/wall_02.obj
- x: 16.7771
  thickness: 0.3
  appearance: {shade: 0.1464, texture_seed: 196298691}
  passage: {shape: sphere, y: -0.6427, z: 2.3237, size: 1.5987}
  mesh: meshes/wall_03.obj
- x: 22.2062
  thickness: 0.3
  appearance: {shade: 0.8842, texture_seed: 1806213763}
  passage: {shape: cube, y: 0.9135, z: 1.755, size: 2.3295}
  mesh: meshes/wall_04.obj
- x: 25.8224
  thickness: 0.3
  appearance: {shade: 0.2158, texture_seed: 1157705142}
  passage: {shape: cube, y: 0.0094, z: 2.3227, size: 2.0208}
  mesh: meshes/wall_05.obj
