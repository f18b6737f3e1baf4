format_version: 1
name: level_018
seed: 5000
corridor: {length: 31.8024, width: 6.0, height: 4.0, shade: 0.5429}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.8024
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7665, texture_seed: 1071069659}
  passage: {shape: sphere, y: -0.8213, z: 2.2882, size: 2.3243}
  mesh: meshes/wall_00.obj
- x: 8.4539
  thickness: 0.3
  appearance: {shade: 0.3422, texture_seed: 1957277575}
  passage: {shape: sphere, y: 0.9677, z: 2.0971, size: 1.3235}
  mesh: meshes/wall_01.obj
- x: 12.0086
  thickness: 0.3
  appearance: {shade: 0.7339, texture_seed: 937046610}
  passage: {shape: cube, y: 0.3807, z: 1.8515, size: 1.5457}
  mesh: meshes/wall_02.obj
- x: 16.128
  thickness: 0.3
  appearance: {shade: 0.102, texture_seed: 1869860499}
  passage: {shape: cube, y: 0.4202, z: 2.614, size: 2.1841}
  mesh: meshes/wall_03.obj
- x: 19.1653
  thickness: 0.3
  appearance: {shade: 0.8206, texture_seed: 1822353703}
  passage: {shape: sphere, y: 0.6221, z: 1.4184, size: 1.3025}
  mesh: meshes/wall_04.obj
- x: 24.0188
  thickness: 0.3
  appearance: {shade: 0.1561, texture_seed: 126493031}
  passage: {shape: cube, y: 0.2561, z: 2.238, size: 1.155}
  mesh: meshes/wall_05.obj
- x: 29.2524
  thickness: 0.3
  appearance: {shade: 0.8816, texture_seed: 2044336194}
  passage: {shape: sphere, y: 0.4185, z: 1.2227, size: 1.4311}
  mesh: meshes/wall_06.obj
