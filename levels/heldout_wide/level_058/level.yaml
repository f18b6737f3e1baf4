format_version: 1
name: level_058
seed: 5000
corridor: {length: 33.5144, width: 6.0, height: 4.0, shade: 0.5838}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.5144
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6567, texture_seed: 780871478}
  passage: {shape: cube, y: 1.0221, z: 1.7908, size: 2.2704}
  mesh: meshes/wall_00.obj
- x: 6.7338
  thickness: 0.3
  appearance: {shade: 0.089, texture_seed: 731981043}
  passage: {shape: cube, y: 1.1401, z: 1.5981, size: 1.907}
  mesh: meshes/wall_01.obj
- x: 11.5698
  thickness: 0.3
  appearance: {shade: 0.6892, texture_seed: 1666496725}
  passage: {shape: cube, y: -0.0375, z: 2.067, size: 1.2293}
  mesh: meshes/wall_02.obj
- x: 15.7734
  thickness: 0.3
  appearance: {shade: 0.2546, texture_seed: 976334474}
  passage: {shape: sphere, y: -1.0806, z: 1.3698, size: 2.1704}
  mesh: meshes/wall_03.obj
- x: 21.7652
  thickness: 0.3
  appearance: {shade: 0.8549, texture_seed: 342728916}
  passage: {shape: sphere, y: 0.8501, z: 2.5321, size: 1.5968}
  mesh: meshes/wall_04.obj
- x: 25.813
  thickness: 0.3
  appearance: {shade: 0.1161, texture_seed: 590101164}
  passage: {shape: sphere, y: -0.96, z: 1.822, size: 1.3794}
  mesh: meshes/wall_05.obj
- x: 30.9644
  thickness: 0.3
  appearance: {shade: 0.7522, texture_seed: 1031114718}
  passage: {shape: cube, y: 1.4416, z: 2.031, size: 1.1663}
  mesh: meshes/wall_06.obj
