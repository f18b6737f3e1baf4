format_version: 1
name: level_000
seed: 5
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1308, texture_seed: 613753789}
  passage: {shape: sphere, y: 0.9238, z: 2.0245, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.77, texture_seed: 2145714367}
  passage: {shape: cube, y: -0.1958, z: 1.3013, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1985, texture_seed: 1812972347}
  passage: {shape: sphere, y: 0.9423, z: 2.0091, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8223, texture_seed: 582937881}
  passage: {shape: sphere, y: -0.1508, z: 2.093, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.2944, texture_seed: 1922960450}
  passage: {shape: sphere, y: 0.7374, z: 1.6356, size: 2.0}
  mesh: meshes/wall_04.obj
