format_version: 1
name: level_021
seed: 4000
corridor: {length: 14.609, width: 6.0, height: 4.0, shade: 0.6303}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.609
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1993, texture_seed: 238569749}
  passage: {shape: sphere, y: 0.861, z: 1.4733, size: 1.6611}
  mesh: meshes/wall_00.obj
- x: 8.0357
  thickness: 0.3
  appearance: {shade: 0.6253, texture_seed: 1551071856}
  passage: {shape: sphere, y: -0.2622, z: 1.2084, size: 1.9736}
  mesh: meshes/wall_01.obj
- x: 12.059
  thickness: 0.3
  appearance: {shade: 0.2941, texture_seed: 228338922}
  passage: {shape: cube, y: -0.6438, z: 1.8072, size: 2.3345}
  mesh: meshes/wall_02.obj
