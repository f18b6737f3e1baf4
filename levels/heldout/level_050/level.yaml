format_version: 1
name: level_050
seed: 4000
corridor: {length: 21.6478, width: 6.0, height: 4.0, shade: 0.4546}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.6478
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7609, texture_seed: 1581997233}
  passage: {shape: sphere, y: 0.6182, z: 1.5203, size: 2.2622}
  mesh: meshes/wall_00.obj
- x: 6.9083
  thickness: 0.3
  appearance: {shade: 0.0822, texture_seed: 38293781}
  passage: {shape: cube, y: -0.3303, z: 1.4172, size: 2.34}
  mesh: meshes/wall_01.obj
- x: 11.2248
  thickness: 0.3
  appearance: {shade: 0.6496, texture_seed: 803769179}
  passage: {shape: sphere, y: -0.2039, z: 1.4591, size: 2.2014}
  mesh: meshes/wall_02.obj
- x: 14.9135
  thickness: 0.3
  appearance: {shade: 0.1024, texture_seed: 1653926619}
  passage: {shape: cube, y: -0.3271, z: 1.7428, size: 2.3066}
  mesh: meshes/wall_03.obj
- x: 19.0978
  thickness: 0.3
  appearance: {shade: 0.6383, texture_seed: 1422391589}
  passage: {shape: cube, y: 0.5169, z: 1.8723, size: 1.6432}
  mesh: meshes/wall_04.obj
