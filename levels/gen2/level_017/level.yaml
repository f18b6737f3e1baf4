format_version: 1
name: level_017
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
  appearance: {shade: 0.2521, texture_seed: 1383068105}
  passage: {shape: sphere, y: 1.0159, z: 2.0538, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7006, texture_seed: 410334116}
  passage: {shape: sphere, y: 0.0832, z: 2.0225, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2774, texture_seed: 1603615327}
  passage: {shape: sphere, y: -1.0404, z: 1.8871, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6539, texture_seed: 402856618}
  passage: {shape: sphere, y: -1.1774, z: 1.7462, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2939, texture_seed: 117701261}
  passage: {shape: sphere, y: -0.6621, z: 1.9073, size: 2.0}
  mesh: meshes/wall_04.obj
