format_version: 1
name: level_083
seed: 4000
corridor: {length: 14.5572, width: 6.0, height: 4.0, shade: 0.486}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 12.5572
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8263, texture_seed: 67900953}
  passage: {shape: sphere, y: 1.4086, z: 1.693, size: 1.8735}
  mesh: meshes/wall_00.obj
- x: 7.4406
  thickness: 0.3
  appearance: {shade: 0.2123, texture_seed: 1978933847}
  passage: {shape: cube, y: 0.8259, z: 1.3924, size: 1.643}
  mesh: meshes/wall_01.obj
- x: 12.0072
  thickness: 0.3
  appearance: {shade: 0.8485, texture_seed: 592619555}
  passage: {shape: sphere, y: 0.0177, z: 1.5951, size: 1.9215}
  mesh: meshes/wall_02.obj
