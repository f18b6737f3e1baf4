format_version: 1
name: level_096
seed: 4000
corridor: {length: 25.8983, width: 6.0, height: 4.0, shade: 0.6272}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.8983
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6882, texture_seed: 1849499235}
  passage: {shape: sphere, y: 0.2596, z: 1.8818, size: 1.9505}
  mesh: meshes/wall_00.obj
- x: 8.1327
  thickness: 0.3
  appearance: {shade: 0.3053, texture_seed: 1474820870}
  passage: {shape: sphere, y: 0.4668, z: 2.2454, size: 1.6622}
  mesh: meshes/wall_01.obj
- x: 11.4132
  thickness: 0.3
  appearance: {shade: 0.7451, texture_seed: 2007707809}
  passage: {shape: cube, y: 1.1342, z: 1.7918, size: 1.6229}
  mesh: meshes/wall_02.obj
- x: 15.7086
  thickness: 0.3
  appearance: {shade: 0.2584, texture_seed: 399356544}
  passage: {shape: cube, y: 1.3943, z: 2.157, size: 2.3384}
  mesh: meshes/wall_03.obj
- x: 19.866
  thickness: 0.3
  appearance: {shade: 0.6509, texture_seed: 669470566}
  passage: {shape: sphere, y: 1.036, z: 2.1974, size: 2.075}
  mesh: meshes/wall_04.obj
- x: 23.3483
  thickness: 0.3
  appearance: {shade: 0.3087, texture_seed: 1785130894}
  passage: {shape: cube, y: -0.16, z: 1.4523, size: 2.0439}
  mesh: meshes/wall_05.obj
