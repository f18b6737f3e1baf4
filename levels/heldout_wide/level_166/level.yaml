format_version: 1
name: level_166
seed: 5000
corridor: {length: 61.3338, width: 6.0, height: 4.0, shade: 0.6204}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 59.3338
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.669, texture_seed: 1289384295}
  passage: {shape: cube, y: 0.1475, z: 1.4358, size: 2.1064}
  mesh: meshes/wall_00.obj
- x: 8.8083
  thickness: 0.3
  appearance: {shade: 0.316, texture_seed: 1677373424}
  passage: {shape: cube, y: 0.9981, z: 2.6259, size: 2.145}
  mesh: meshes/wall_01.obj
- x: 13.4886
  thickness: 0.3
  appearance: {shade: 0.6867, texture_seed: 241039643}
  passage: {shape: sphere, y: 0.5294, z: 2.6249, size: 1.1996}
  mesh: meshes/wall_02.obj
- x: 18.5977
  thickness: 0.3
  appearance: {shade: 0.3365, texture_seed: 737693716}
  passage: {shape: cube, y: -1.037, z: 2.124, size: 2.1944}
  mesh: meshes/wall_03.obj
- x: 24.2182
  thickness: 0.3
  appearance: {shade: 0.7212, texture_seed: 131805064}
  passage: {shape: cube, y: -0.4506, z: 2.4063, size: 2.0762}
  mesh: meshes/wall_04.obj
- x: 27.6853
  thickness: 0.3
  appearance: {shade: 0.1816, texture_seed: 782260281}
  passage: {shape: sphere, y: 1.3423, z: 2.5555, size: 1.6914}
  mesh: meshes/wall_05.obj
- x: 33.3481
  thickness: 0.3
  appearance: {shade: 0.8492, texture_seed: 1650608354}
  passage: {shape: sphere, y: 1.0257, z: 2.5821, size: 1.9386}
  mesh: meshes/wall_06.obj
- x: 38.6484
  thickness: 0.3
  appearance: {shade: 0.2329, texture_seed: 119043018}
  passage: {shape: sphere, y: -1.1169, z: 2.1904, size: 2.2605}
  mesh: meshes/wall_07.obj
- x: 43.5571
  thickness: 0.3
  appearance: {shade: 0.7177, texture_seed: 210391966}
  passage: {shape: sphere, y: 0.0621, z: 2.7272, size: 1.9274}
  mesh: meshes/wall_08.obj
- x: 46.7895
  thickness: 0.3
  appearance: {shade: 0.2872, texture_seed: 733308635}
  passage: {shape: cube, y: -0.3819, z: 2.1723, size: 1.2879}
  mesh: meshes/wall_09.obj
- x: 51.5688
  thickness: 0.3
  appearance: {shade: 0.8074, texture_seed: 402654801}
  passage: {shape: cube, y: 0.4121, z: 2.34, size: 1.1655}
  mesh: meshes/wall_10.obj
- x: 54.8595
  thickness: 0.3
  appearance: {shade: 0.2434, texture_seed: 1929734172}
  passage: {shape: sphere, y: 1.2197, z: 1.4134, size: 2.3969}
  mesh: meshes/wall_11.obj
- x: 58.7838
  thickness: 0.3
  appearance: {shade: 0.7418, texture_seed: 707317361}
  passage: {shape: sphere, y: -0.5338, z: 2.4713, size: 1.2091}
  mesh: meshes/wall_12.obj
