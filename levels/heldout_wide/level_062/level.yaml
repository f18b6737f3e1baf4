format_version: 1
name: level_062
seed: 5000
corridor: {length: 74.858, width: 6.0, height: 4.0, shade: 0.5442}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 72.858
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3592, texture_seed: 1922405433}
  passage: {shape: cube, y: 1.1145, z: 1.9275, size: 1.7016}
  mesh: meshes/wall_00.obj
- x: 6.6861
  thickness: 0.3
  appearance: {shade: 0.5875, texture_seed: 826106345}
  passage: {shape: cube, y: 0.3064, z: 1.7726, size: 2.3409}
  mesh: meshes/wall_01.obj
- x: 10.9976
  thickness: 0.3
  appearance: {shade: 0.3414, texture_seed: 1104681673}
  passage: {shape: cube, y: 1.0544, z: 2.0017, size: 1.8131}
  mesh: meshes/wall_02.obj
- x: 16.7029
  thickness: 0.3
  appearance: {shade: 0.8715, texture_seed: 1596482639}
  passage: {shape: sphere, y: 0.3235, z: 2.1229, size: 2.1869}
  mesh: meshes/wall_03.obj
- x: 21.8721
  thickness: 0.3
  appearance: {shade: 0.113, texture_seed: 1066078679}
  passage: {shape: cube, y: 0.6617, z: 1.7478, size: 1.45}
  mesh: meshes/wall_04.obj
- x: 26.8976
  thickness: 0.3
  appearance: {shade: 0.7049, texture_seed: 565038090}
  passage: {shape: sphere, y: -1.0305, z: 2.0188, size: 2.3531}
  mesh: meshes/wall_05.obj
- x: 32.7769
  thickness: 0.3
  appearance: {shade: 0.1459, texture_seed: 349076480}
  passage: {shape: sphere, y: -0.8327, z: 1.7733, size: 1.9154}
  mesh: meshes/wall_06.obj
- x: 37.9329
  thickness: 0.3
  appearance: {shade: 0.5945, texture_seed: 2052969864}
  passage: {shape: sphere, y: 1.1083, z: 1.7214, size: 1.4515}
  mesh: meshes/wall_07.obj
- x: 42.5329
  thickness: 0.3
  appearance: {shade: 0.3397, texture_seed: 1383972365}
  passage: {shape: cube, y: -1.2203, z: 2.7003, size: 1.733}
  mesh: meshes/wall_08.obj
- x: 46.2225
  thickness: 0.3
  appearance: {shade: 0.8312, texture_seed: 1556551420}
  passage: {shape: cube, y: 1.0363, z: 2.032, size: 2.0555}
  mesh: meshes/wall_09.obj
- x: 52.1154
  thickness: 0.3
  appearance: {shade: 0.3443, texture_seed: 308438755}
  passage: {shape: cube, y: -0.1086, z: 1.3333, size: 1.0912}
  mesh: meshes/wall_10.obj
- x: 56.7473
  thickness: 0.3
  appearance: {shade: 0.8368, texture_seed: 1473784921}
  passage: {shape: sphere, y: -0.6009, z: 1.3839, size: 1.8595}
  mesh: meshes/wall_11.obj
- x: 62.7399
  thickness: 0.3
  appearance: {shade: 0.3121, texture_seed: 1119079716}
  passage: {shape: cube, y: -0.1666, z: 1.3978, size: 2.2982}
  mesh: meshes/wall_12.obj
- x: 68.0564
  thickness: 0.3
  appearance: {shade: 0.643, texture_seed: 708369758}
  passage: {shape: cube, y: 1.1741, z: 1.8772, size: 2.3267}
  mesh: meshes/wall_13.obj
- x: 72.308
  thickness: 0.3
  appearance: {shade: 0.1106, texture_seed: 511142256}
  passage: {shape: sphere, y: -0.6444, z: 2.4258, size: 1.7821}
  mesh: meshes/wall_14.obj
