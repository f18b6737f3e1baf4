format_version: 1
name: level_011
seed: 4000
corridor: {length: 18.8748, width: 6.0, height: 4.0, shade: 0.4768}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.8748
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2485, texture_seed: 18050732}
  passage: {shape: cube, y: -1.1954, z: 2.4241, size: 1.7821}
  mesh: meshes/wall_00.obj
- x: 8.4296
  thickness: 0.3
  appearance: {shade: 0.7895, texture_seed: 2041738705}
  passage: {shape: cube, y: -1.0898, z: 2.6643, size: 2.0779}
  mesh: meshes/wall_01.obj
- x: 12.3479
  thickness: 0.3
  appearance: {shade: 0.323, texture_seed: 529838319}
  passage: {shape: sphere, y: -0.1595, z: 2.4285, size: 2.024}
  mesh: meshes/wall_02.obj
- x: 16.3248
  thickness: 0.3
  appearance: {shade: 0.7939, texture_seed: 1550130535}
  passage: {shape: sphere, y: 0.9628, z: 1.7928, size: 2.3337}
  mesh: meshes/wall_03.obj
