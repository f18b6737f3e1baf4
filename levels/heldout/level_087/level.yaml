format_version: 1
name: level_087
seed: 4000
corridor: {length: 22.4971, width: 6.0, height: 4.0, shade: 0.6368}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.4971
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3197, texture_seed: 462908374}
  passage: {shape: cube, y: -1.244, z: 1.6512, size: 2.0299}
  mesh: meshes/wall_00.obj
- x: 7.9339
  thickness: 0.3
  appearance: {shade: 0.6643, texture_seed: 1624374243}
  passage: {shape: cube, y: -1.0073, z: 2.1493, size: 1.9555}
  mesh: meshes/wall_01.obj
- x: 12.2725
  thickness: 0.3
  appearance: {shade: 0.1029, texture_seed: 1034612328}
  passage: {shape: sphere, y: -0.9637, z: 2.7816, size: 2.0017}
  mesh: meshes/wall_02.obj
- x: 15.3429
  thickness: 0.3
  appearance: {shade: 0.7656, texture_seed: 277540093}
  passage: {shape: sphere, y: -0.4293, z: 1.9883, size: 2.0297}
  mesh: meshes/wall_03.obj
- x: 19.9471
  thickness: 0.3
  appearance: {shade: 0.2799, texture_seed: 478518011}
  passage: {shape: sphere, y: -1.0933, z: 1.4279, size: 2.0428}
  mesh: meshes/wall_04.obj
