format_version: 1
name: level_007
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
  appearance: {shade: 0.2839, texture_seed: 1065221067}
  passage: {shape: sphere, y: -0.9138, z: 1.5798, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6809, texture_seed: 1987129168}
  passage: {shape: sphere, y: 0.1403, z: 1.375, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2657, texture_seed: 146691921}
  passage: {shape: sphere, y: 0.8294, z: 1.4804, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8146, texture_seed: 23485320}
  passage: {shape: sphere, y: 1.406, z: 2.0035, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2374, texture_seed: 2032860387}
  passage: {shape: sphere, y: 1.0334, z: 1.4752, size: 2.0}
  mesh: meshes/wall_04.obj
