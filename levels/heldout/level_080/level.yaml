format_version: 1
name: level_080
seed: 4000
corridor: {length: 21.2779, width: 6.0, height: 4.0, shade: 0.6667}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.2779
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2181, texture_seed: 926457387}
  passage: {shape: sphere, y: 0.9536, z: 2.6372, size: 1.8665}
  mesh: meshes/wall_00.obj
- x: 7.2337
  thickness: 0.3
  appearance: {shade: 0.8256, texture_seed: 1003579001}
  passage: {shape: cube, y: 0.9034, z: 2.5092, size: 1.6498}
  mesh: meshes/wall_01.obj
- x: 10.6782
  thickness: 0.3
  appearance: {shade: 0.2065, texture_seed: 1125366413}
  passage: {shape: sphere, y: 0.9488, z: 2.1981, size: 2.2532}
  mesh: meshes/wall_02.obj
- x: 15.0719
  thickness: 0.3
  appearance: {shade: 0.8629, texture_seed: 625605203}
  passage: {shape: cube, y: 1.1873, z: 2.0975, size: 2.2787}
  mesh: meshes/wall_03.obj
- x: 18.7279
  thickness: 0.3
  appearance: {shade: 0.2144, texture_seed: 482315522}
  passage: {shape: sphere, y: 0.0483, z: 2.7237, size: 1.9155}
  mesh: meshes/wall_04.obj
