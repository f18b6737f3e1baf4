format_version: 1
name: level_190
seed: 5000
corridor: {length: 21.4443, width: 6.0, height: 4.0, shade: 0.542}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.4443
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0965, texture_seed: 327336275}
  passage: {shape: cube, y: 0.0632, z: 1.29, size: 1.8001}
  mesh: meshes/wall_00.obj
- x: 9.4697
  thickness: 0.3
  appearance: {shade: 0.6441, texture_seed: 1502685881}
  passage: {shape: cube, y: 1.2569, z: 2.0783, size: 1.6013}
  mesh: meshes/wall_01.obj
- x: 14.1257
  thickness: 0.3
  appearance: {shade: 0.1169, texture_seed: 1808740981}
  passage: {shape: sphere, y: -1.0392, z: 1.9557, size: 2.1096}
  mesh: meshes/wall_02.obj
- x: 18.8943
  thickness: 0.3
  appearance: {shade: 0.8159, texture_seed: 1844855101}
  passage: {shape: sphere, y: -0.5013, z: 2.5017, size: 1.3088}
  mesh: meshes/wall_03.obj
