format_version: 1
name: level_010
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
  appearance: {shade: 0.2162, texture_seed: 764093289}
  passage: {shape: cube, y: 0.4826, z: 1.7884, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7458, texture_seed: 497431977}
  passage: {shape: cube, y: -0.6005, z: 1.9389, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3035, texture_seed: 1198304595}
  passage: {shape: cube, y: 0.3901, z: 2.6457, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8133, texture_seed: 343246318}
  passage: {shape: cube, y: -0.7076, z: 2.2095, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2618, texture_seed: 1488670330}
  passage: {shape: cube, y: -0.2032, z: 2.689, size: 2.0}
  mesh: meshes/wall_04.obj
