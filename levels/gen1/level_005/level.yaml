format_version: 1
name: level_005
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
  appearance: {shade: 0.2482, texture_seed: 433029731}
  passage: {shape: cube, y: -1.3835, z: 1.415, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7795, texture_seed: 1269600705}
  passage: {shape: cube, y: -0.7109, z: 1.3751, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1245, texture_seed: 216212147}
  passage: {shape: cube, y: -0.6987, z: 1.9856, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.71, texture_seed: 1097681001}
  passage: {shape: cube, y: -1.3844, z: 1.4735, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.169, texture_seed: 1762255974}
  passage: {shape: cube, y: -1.4024, z: 2.047, size: 2.0}
  mesh: meshes/wall_04.obj
