format_version: 1
name: level_011
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1798, texture_seed: 1152535279}
  passage: {shape: cube, y: 0.6303, z: 1.8478, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.7562, texture_seed: 1349837927}
  passage: {shape: cube, y: 0.3647, z: 1.8055, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2722, texture_seed: 619571234}
  passage: {shape: cube, y: 0.2754, z: 1.2563, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.796, texture_seed: 479807111}
  passage: {shape: cube, y: -0.3709, z: 1.4134, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1881, texture_seed: 721221750}
  passage: {shape: cube, y: 0.3924, z: 1.5844, size: 2.0}
  mesh: meshes/wall_04.obj
