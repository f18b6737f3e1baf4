format_version: 1
name: level_087
seed: 5000
corridor: {length: 41.2357, width: 6.0, height: 4.0, shade: 0.5272}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 39.2357
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3187, texture_seed: 1090336457}
  passage: {shape: cube, y: 0.3787, z: 2.2906, size: 1.8172}
  mesh: meshes/wall_00.obj
- x: 8.6342
  thickness: 0.3
  appearance: {shade: 0.8516, texture_seed: 1055451919}
  passage: {shape: sphere, y: 1.3178, z: 1.5742, size: 1.4262}
  mesh: meshes/wall_01.obj
- x: 12.4255
  thickness: 0.3
  appearance: {shade: 0.2051, texture_seed: 922273247}
  passage: {shape: cube, y: -0.2238, z: 1.8056, size: 1.9987}
  mesh: meshes/wall_02.obj
- x: 15.9869
  thickness: 0.3
  appearance: {shade: 0.7329, texture_seed: 2038505106}
  passage: {shape: cube, y: -1.0998, z: 2.0647, size: 1.93}
  mesh: meshes/wall_03.obj
- x: 20.3742
  thickness: 0.3
  appearance: {shade: 0.2033, texture_seed: 1355331093}
  passage: {shape: sphere, y: 1.3131, z: 1.5303, size: 1.3155}
  mesh: meshes/wall_04.obj
- x: 25.656
  thickness: 0.3
  appearance: {shade: 0.8066, texture_seed: 1888781129}
  passage: {shape: cube, y: 1.4071, z: 2.0457, size: 2.312}
  mesh: meshes/wall_05.obj
- x: 29.0958
  thickness: 0.3
  appearance: {shade: 0.2685, texture_seed: 816616662}
  passage: {shape: sphere, y: -0.6147, z: 1.3168, size: 2.2214}
  mesh: meshes/wall_06.obj
- x: 33.3126
  thickness: 0.3
  appearance: {shade: 0.6149, texture_seed: 1407746578}
  passage: {shape: cube, y: 1.0354, z: 2.5597, size: 1.0931}
  mesh: meshes/wall_07.obj
- x: 38.6857
  thickness: 0.3
  appearance: {shade: 0.2239, texture_seed: 965795979}
  passage: {shape: cube, y: -1.3409, z: 2.0916, size: 2.2476}
  mesh: meshes/wall_08.obj
