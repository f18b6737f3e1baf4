format_version: 1
name: level_026
seed: 4000
corridor: {length: 13.4542, width: 6.0, height: 4.0, shade: 0.5766}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.4542
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7335, texture_seed: 1752967813}
  passage: {shape: cube, y: -1.4736, z: 1.4474, size: 1.9947}
  mesh: meshes/wall_00.obj
- x: 6.8353
  thickness: 0.3
  appearance: {shade: 0.2536, texture_seed: 1742267245}
  passage: {shape: cube, y: -1.0512, z: 1.9857, size: 1.9403}
  mesh: meshes/wall_01.obj
- x: 10.9042
  thickness: 0.3
  appearance: {shade: 0.7457, texture_seed: 845800098}
  passage: {shape: sphere, y: -0.7987, z: 2.2718, size: 1.7777}
  mesh: meshes/wall_02.obj
