format_version: 1
name: level_127
seed: 5000
corridor: {length: 10.1095, width: 6.0, height: 4.0, shade: 0.5448}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 8.1095
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1793, texture_seed: 618165540}
  passage: {shape: cube, y: 0.6227, z: 1.8359, size: 1.86}
  mesh: meshes/wall_00.obj
- x: 7.5595
  thickness: 0.3
  appearance: {shade: 0.7961, texture_seed: 1742523588}
  passage: {shape: sphere, y: -0.7797, z: 1.3206, size: 2.1192}
  mesh: meshes/wall_01.obj
