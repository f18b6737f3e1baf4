format_version: 1
name: level_018
seed: 3000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2972, texture_seed: 946266950}
  passage: {shape: sphere, y: -0.3214, z: 2.1809, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.776, texture_seed: 669819530}
  passage: {shape: sphere, y: 0.0853, z: 2.2738, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2499, texture_seed: 1524843118}
  passage: {shape: sphere, y: 0.2889, z: 2.1681, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6418, texture_seed: 1468372257}
  passage: {shape: sphere, y: 0.5455, z: 1.5235, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.142, texture_seed: 929622032}
  passage: {shape: sphere, y: 1.1122, z: 1.5093, size: 2.0}
  mesh: meshes/wall_04.obj
