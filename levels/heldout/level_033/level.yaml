format_version: 1
name: level_033
seed: 4000
corridor: {length: 20.9651, width: 6.0, height: 4.0, shade: 0.5057}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.9651
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2601, texture_seed: 846485942}
  passage: {shape: sphere, y: 1.4731, z: 2.368, size: 1.9425}
  mesh: meshes/wall_00.obj
- x: 6.7857
  thickness: 0.3
  appearance: {shade: 0.8474, texture_seed: 1129674946}
  passage: {shape: cube, y: 0.9702, z: 2.5192, size: 1.6763}
  mesh: meshes/wall_01.obj
- x: 11.2277
  thickness: 0.3
  appearance: {shade: 0.2966, texture_seed: 492760103}
  passage: {shape: sphere, y: -0.1951, z: 1.8017, size: 1.8423}
  mesh: meshes/wall_02.obj
- x: 14.5732
  thickness: 0.3
  appearance: {shade: 0.8436, texture_seed: 15530182}
  passage: {shape: sphere, y: 0.9668, z: 1.4199, size: 1.7681}
  mesh: meshes/wall_03.obj
- x: 18.4151
  thickness: 0.3
  appearance: {shade: 0.2305, texture_seed: 1280530551}
  passage: {shape: sphere, y: 0.389, z: 1.8271, size: 1.9489}
  mesh: meshes/wall_04.obj
