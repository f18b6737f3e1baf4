format_version: 1
name: level_027
seed: 4000
corridor: {length: 18.7088, width: 6.0, height: 4.0, shade: 0.5732}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.7088
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2168, texture_seed: 1344989850}
  passage: {shape: sphere, y: -1.0974, z: 1.5095, size: 2.0823}
  mesh: meshes/wall_00.obj
- x: 8.3368
  thickness: 0.3
  appearance: {shade: 0.5868, texture_seed: 317191964}
  passage: {shape: sphere, y: -0.52, z: 2.026, size: 2.0799}
  mesh: meshes/wall_01.obj
- x: 12.328
  thickness: 0.3
  appearance: {shade: 0.2898, texture_seed: 1411296537}
  passage: {shape: sphere, y: 0.3347, z: 1.4502, size: 2.2535}
  mesh: meshes/wall_02.obj
- x: 16.1588
  thickness: 0.3
  appearance: {shade: 0.6105, texture_seed: 728200269}
  passage: {shape: sphere, y: 0.554, z: 1.2456, size: 1.6042}
  mesh: meshes/wall_03.obj
