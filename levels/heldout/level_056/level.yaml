format_version: 1
name: level_056
seed: 4000
corridor: {length: 21.9219, width: 6.0, height: 4.0, shade: 0.59}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.9219
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2048, texture_seed: 1111666323}
  passage: {shape: sphere, y: -0.7245, z: 2.4483, size: 1.8613}
  mesh: meshes/wall_00.obj
- x: 7.264
  thickness: 0.3
  appearance: {shade: 0.8069, texture_seed: 821093639}
  passage: {shape: sphere, y: -1.1002, z: 2.0883, size: 2.2555}
  mesh: meshes/wall_01.obj
- x: 12.0777
  thickness: 0.3
  appearance: {shade: 0.2475, texture_seed: 1073810079}
  passage: {shape: cube, y: -0.4271, z: 2.0188, size: 2.0929}
  mesh: meshes/wall_02.obj
- x: 16.147
  thickness: 0.3
  appearance: {shade: 0.7794, texture_seed: 1162621023}
  passage: {shape: sphere, y: -1.2529, z: 2.7091, size: 2.0999}
  mesh: meshes/wall_03.obj
- x: 19.3719
  thickness: 0.3
  appearance: {shade: 0.2568, texture_seed: 791741907}
  passage: {shape: cube, y: -1.4912, z: 2.4994, size: 1.9123}
  mesh: meshes/wall_04.obj
