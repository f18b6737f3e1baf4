format_version: 1
name: level_030
seed: 4000
corridor: {length: 13.8069, width: 6.0, height: 4.0, shade: 0.6805}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.8069
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7941, texture_seed: 1070431288}
  passage: {shape: cube, y: 0.3499, z: 1.8349, size: 2.1714}
  mesh: meshes/wall_00.obj
- x: 8.0692
  thickness: 0.3
  appearance: {shade: 0.1742, texture_seed: 1814012173}
  passage: {shape: cube, y: 0.5888, z: 2.1571, size: 1.7231}
  mesh: meshes/wall_01.obj
- x: 11.2569
  thickness: 0.3
  appearance: {shade: 0.8099, texture_seed: 1070631718}
  passage: {shape: sphere, y: 0.7972, z: 2.6762, size: 1.8389}
  mesh: meshes/wall_02.obj
