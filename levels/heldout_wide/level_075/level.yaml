format_version: 1
name: level_075
seed: 5000
corridor: {length: 37.3958, width: 6.0, height: 4.0, shade: 0.4404}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 35.3958
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1777, texture_seed: 392612563}
  passage: {shape: sphere, y: -0.8644, z: 1.2878, size: 1.8706}
  mesh: meshes/wall_00.obj
- x: 9.5499
  thickness: 0.3
  appearance: {shade: 0.6382, texture_seed: 358558529}
  passage: {shape: sphere, y: 0.7535, z: 2.3731, size: 2.0378}
  mesh: meshes/wall_01.obj
- x: 13.8044
  thickness: 0.3
  appearance: {shade: 0.2333, texture_seed: 1009541851}
  passage: {shape: cube, y: -1.1145, z: 2.0208, size: 2.1576}
  mesh: meshes/wall_02.obj
- x: 16.9689
  thickness: 0.3
  appearance: {shade: 0.5923, texture_seed: 125971958}
  passage: {shape: sphere, y: 0.2099, z: 2.1156, size: 2.2988}
  mesh: meshes/wall_03.obj
- x: 21.4703
  thickness: 0.3
  appearance: {shade: 0.2082, texture_seed: 988314627}
  passage: {shape: cube, y: -0.6383, z: 1.8044, size: 1.9552}
  mesh: meshes/wall_04.obj
- x: 26.1185
  thickness: 0.3
  appearance: {shade: 0.6311, texture_seed: 2086226147}
  passage: {shape: sphere, y: 0.7103, z: 2.5976, size: 1.2207}
  mesh: meshes/wall_05.obj
- x: 30.7389
  thickness: 0.3
  appearance: {shade: 0.0986, texture_seed: 665640613}
  passage: {shape: sphere, y: -0.0111, z: 2.6446, size: 1.1539}
  mesh: meshes/wall_06.obj
- x: 34.8458
  thickness: 0.3
  appearance: {shade: 0.7384, texture_seed: 1751874710}
  passage: {shape: cube, y: -0.7858, z: 2.2244, size: 1.0886}
  mesh: meshes/wall_07.obj
