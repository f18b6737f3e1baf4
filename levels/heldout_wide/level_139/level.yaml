format_version: 1
name: level_139
seed: 5000
corridor: {length: 28.8502, width: 6.0, height: 4.0, shade: 0.6722}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.8502
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6187, texture_seed: 1672675290}
  passage: {shape: sphere, y: -1.1721, z: 1.6622, size: 1.9369}
  mesh: meshes/wall_00.obj
- x: 7.1054
  thickness: 0.3
  appearance: {shade: 0.2171, texture_seed: 159329600}
  passage: {shape: sphere, y: -0.5525, z: 1.9612, size: 1.3621}
  mesh: meshes/wall_01.obj
- x: 10.9359
  thickness: 0.3
  appearance: {shade: 0.8572, texture_seed: 689684701}
  passage: {shape: sphere, y: 0.8923, z: 1.9532, size: 2.2451}
  mesh: meshes/wall_02.obj
- x: 16.9056
  thickness: 0.3
  appearance: {shade: 0.128, texture_seed: 1520642609}
  passage: {shape: sphere, y: 0.3043, z: 1.7958, size: 1.3209}
  mesh: meshes/wall_03.obj
- x: 21.0834
  thickness: 0.3
  appearance: {shade: 0.742, texture_seed: 1255302382}
  passage: {shape: sphere, y: -0.6133, z: 1.994, size: 2.1912}
  mesh: meshes/wall_04.obj
- x: 26.3002
  thickness: 0.3
  appearance: {shade: 0.3592, texture_seed: 1608070670}
  passage: {shape: cube, y: -0.6306, z: 1.7593, size: 1.1612}
  mesh: meshes/wall_05.obj
