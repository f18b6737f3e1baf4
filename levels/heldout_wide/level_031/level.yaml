format_version: 1
name: level_031
seed: 5000
corridor: {length: 31.642, width: 6.0, height: 4.0, shade: 0.5857}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.642
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7762, texture_seed: 603257161}
  passage: {shape: cube, y: 1.0835, z: 1.2714, size: 1.4869}
  mesh: meshes/wall_00.obj
- x: 8.7259
  thickness: 0.3
  appearance: {shade: 0.293, texture_seed: 47462591}
  passage: {shape: cube, y: 1.1639, z: 1.4872, size: 1.3749}
  mesh: meshes/wall_01.obj
- x: 11.7752
  thickness: 0.3
  appearance: {shade: 0.6427, texture_seed: 1936854251}
  passage: {shape: sphere, y: 1.3882, z: 2.6685, size: 1.7412}
  mesh: meshes/wall_02.obj
- x: 16.986
  thickness: 0.3
  appearance: {shade: 0.3559, texture_seed: 1941806973}
  passage: {shape: cube, y: 0.3812, z: 2.5221, size: 1.7006}
  mesh: meshes/wall_03.obj
- x: 21.6033
  thickness: 0.3
  appearance: {shade: 0.7723, texture_seed: 1536397050}
  passage: {shape: cube, y: -1.3003, z: 2.0601, size: 1.7345}
  mesh: meshes/wall_04.obj
- x: 24.6376
  thickness: 0.3
  appearance: {shade: 0.1644, texture_seed: 2040297489}
  passage: {shape: sphere, y: -0.9456, z: 1.2223, size: 1.2821}
  mesh: meshes/wall_05.obj
- x: 29.092
  thickness: 0.3
  appearance: {shade: 0.7226, texture_seed: 583789519}
  passage: {shape: sphere, y: -1.3276, z: 2.0908, size: 2.126}
  mesh: meshes/wall_06.obj
