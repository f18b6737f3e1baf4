format_version: 1
name: level_012
seed: 5000
corridor: {length: 25.036, width: 6.0, height: 4.0, shade: 0.5807}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.036
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7754, texture_seed: 1953437777}
  passage: {shape: cube, y: -0.2844, z: 1.7061, size: 2.1878}
  mesh: meshes/wall_00.obj
- x: 7.8434
  thickness: 0.3
  appearance: {shade: 0.2135, texture_seed: 358611645}
  passage: {shape: cube, y: 1.4444, z: 1.8235, size: 1.3341}
  mesh: meshes/wall_01.obj
- x: 12.6727
  thickness: 0.3
  appearance: {shade: 0.8277, texture_seed: 993173787}
  passage: {shape: sphere, y: -0.9368, z: 1.6469, size: 2.2161}
  mesh: meshes/wall_02.obj
- x: 17.2841
  thickness: 0.3
  appearance: {shade: 0.2405, texture_seed: 1516266143}
  passage: {shape: sphere, y: -0.6182, z: 1.6749, size: 1.6166}
  mesh: meshes/wall_03.obj
- x: 22.486
  thickness: 0.3
  appearance: {shade: 0.6621, texture_seed: 1592085622}
  passage: {shape: sphere, y: 0.2362, z: 1.8493, size: 2.3434}
  mesh: meshes/wall_04.obj
