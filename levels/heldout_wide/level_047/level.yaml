format_version: 1
name: level_047
seed: 5000
corridor: {length: 57.6215, width: 6.0, height: 4.0, shade: 0.5334}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 55.6215
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2739, texture_seed: 1207218759}
  passage: {shape: sphere, y: -1.4786, z: 2.0136, size: 1.2831}
  mesh: meshes/wall_00.obj
- x: 9.3307
  thickness: 0.3
  appearance: {shade: 0.8672, texture_seed: 933199734}
  passage: {shape: sphere, y: -0.8373, z: 1.8071, size: 1.5042}
  mesh: meshes/wall_01.obj
- x: 15.0265
  thickness: 0.3
  appearance: {shade: 0.2924, texture_seed: 488320413}
  passage: {shape: sphere, y: 0.3371, z: 2.4181, size: 2.3896}
  mesh: meshes/wall_02.obj
- x: 19.5564
  thickness: 0.3
  appearance: {shade: 0.6205, texture_seed: 1713389590}
  passage: {shape: sphere, y: -1.1723, z: 1.8795, size: 1.9671}
  mesh: meshes/wall_03.obj
- x: 22.6754
  thickness: 0.3
  appearance: {shade: 0.1933, texture_seed: 1195348108}
  passage: {shape: cube, y: 0.4442, z: 1.8829, size: 2.3759}
  mesh: meshes/wall_04.obj
- x: 26.1743
  thickness: 0.3
  appearance: {shade: 0.8604, texture_seed: 1611866526}
  passage: {shape: sphere, y: -0.1686, z: 2.62, size: 2.333}
  mesh: meshes/wall_05.obj
- x: 30.6206
  thickness: 0.3
  appearance: {shade: 0.2548, texture_seed: 988096687}
  passage: {shape: sphere, y: -0.9507, z: 1.3911, size: 2.3464}
  mesh: meshes/wall_06.obj
- x: 35.4318
  thickness: 0.3
  appearance: {shade: 0.6509, texture_seed: 1277684808}
  passage: {shape: sphere, y: 0.3032, z: 1.2103, size: 1.1417}
  mesh: meshes/wall_07.obj
- x: 41.2803
  thickness: 0.3
  appearance: {shade: 0.3568, texture_seed: 1887706042}
  passage: {shape: cube, y: -0.049, z: 1.9827, size: 1.3718}
  mesh: meshes/wall_08.obj
- x: 46.216
  thickness: 0.3
  appearance: {shade: 0.8675, texture_seed: 1347403977}
  passage: {shape: cube, y: -0.4207, z: 1.2651, size: 1.2388}
  mesh: meshes/wall_09.obj
- x: 49.3502
  thickness: 0.3
  appearance: {shade: 0.2415, texture_seed: 958033952}
  passage: {shape: sphere, y: 0.0605, z: 2.657, size: 1.6727}
  mesh: meshes/wall_10.obj
- x: 55.0715
  thickness: 0.3
  appearance: {shade: 0.7676, texture_seed: 43353649}
  passage: {shape: sphere, y: 1.3104, z: 1.6434, size: 1.3756}
  mesh: meshes/wall_11.obj
