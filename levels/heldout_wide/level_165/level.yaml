format_version: 1
name: level_165
seed: 5000
corridor: {length: 62.8307, width: 6.0, height: 4.0, shade: 0.4134}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 60.8307
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5986, texture_seed: 66201544}
  passage: {shape: cube, y: -0.9562, z: 1.662, size: 1.6285}
  mesh: meshes/wall_00.obj
- x: 9.3518
  thickness: 0.3
  appearance: {shade: 0.1471, texture_seed: 279173461}
  passage: {shape: cube, y: 0.8576, z: 1.8279, size: 1.8186}
  mesh: meshes/wall_01.obj
- x: 12.5888
  thickness: 0.3
  appearance: {shade: 0.6158, texture_seed: 1285103848}
  passage: {shape: cube, y: 1.3015, z: 1.8661, size: 1.0539}
  mesh: meshes/wall_02.obj
- x: 17.9982
  thickness: 0.3
  appearance: {shade: 0.2183, texture_seed: 1219080255}
  passage: {shape: sphere, y: -0.1541, z: 1.4371, size: 1.1534}
  mesh: meshes/wall_03.obj
- x: 23.245
  thickness: 0.3
  appearance: {shade: 0.766, texture_seed: 1452026677}
  passage: {shape: cube, y: -1.3236, z: 2.1723, size: 1.9598}
  mesh: meshes/wall_04.obj
- x: 26.8704
  thickness: 0.3
  appearance: {shade: 0.2737, texture_seed: 124621000}
  passage: {shape: sphere, y: -1.0651, z: 2.2211, size: 1.7465}
  mesh: meshes/wall_05.obj
- x: 30.7742
  thickness: 0.3
  appearance: {shade: 0.6655, texture_seed: 1161176332}
  passage: {shape: sphere, y: -1.3691, z: 2.5727, size: 1.2124}
  mesh: meshes/wall_06.obj
- x: 36.101
  thickness: 0.3
  appearance: {shade: 0.1216, texture_seed: 2052660010}
  passage: {shape: sphere, y: -0.3652, z: 1.7767, size: 1.4834}
  mesh: meshes/wall_07.obj
- x: 40.2342
  thickness: 0.3
  appearance: {shade: 0.6581, texture_seed: 1301422219}
  passage: {shape: sphere, y: -0.6001, z: 2.6897, size: 1.4876}
  mesh: meshes/wall_08.obj
- x: 46.18
  thickness: 0.3
  appearance: {shade: 0.2745, texture_seed: 988762}
  passage: {shape: cube, y: -0.298, z: 1.9416, size: 1.8851}
  mesh: meshes/wall_09.obj
- x: 49.3739
  thickness: 0.3
  appearance: {shade: 0.6545, texture_seed: 533736987}
  passage: {shape: cube, y: -1.4879, z: 1.5466, size: 1.5514}
  mesh: meshes/wall_10.obj
- x: 55.3146
  thickness: 0.3
  appearance: {shade: 0.1517, texture_seed: 280050455}
  passage: {shape: sphere, y: -0.4641, z: 2.0817, size: 1.0944}
  mesh: meshes/wall_11.obj
- x: 60.2807
  thickness: 0.3
  appearance: {shade: 0.8327, texture_seed: 755793106}
  passage: {shape: cube, y: 1.4214, z: 2.2485, size: 1.909}
  mesh: meshes/wall_12.obj
