format_version: 1
name: level_004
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
  appearance: {shade: 0.1271, texture_seed: 140892045}
  passage: {shape: sphere, y: -0.4333, z: 1.3483, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6413, texture_seed: 1352004857}
  passage: {shape: sphere, y: 0.2681, z: 1.6015, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.3165, texture_seed: 993657904}
  passage: {shape: sphere, y: -0.1644, z: 1.9817, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.67, texture_seed: 1623830923}
  passage: {shape: sphere, y: 0.8233, z: 2.2456, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2499, texture_seed: 1765158138}
  passage: {shape: sphere, y: 1.4588, z: 1.5081, size: 2.0}
  mesh: meshes/wall_04.obj
