format_version: 1
name: level_122
seed: 5000
corridor: {length: 68.6574, width: 6.0, height: 4.0, shade: 0.4905}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 66.6574
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6909, texture_seed: 1201905349}
  passage: {shape: sphere, y: 0.438, z: 1.5621, size: 1.6949}
  mesh: meshes/wall_00.obj
- x: 7.4773
  thickness: 0.3
  appearance: {shade: 0.2643, texture_seed: 816787807}
  passage: {shape: cube, y: 0.4576, z: 1.6906, size: 2.3763}
  mesh: meshes/wall_01.obj
- x: 13.2851
  thickness: 0.3
  appearance: {shade: 0.6194, texture_seed: 1340131626}
  passage: {shape: cube, y: -0.69, z: 2.618, size: 2.2367}
  mesh: meshes/wall_02.obj
- x: 18.5382
  thickness: 0.3
  appearance: {shade: 0.3028, texture_seed: 1466160974}
  passage: {shape: sphere, y: 0.6124, z: 1.931, size: 2.3787}
  mesh: meshes/wall_03.obj
- x: 22.174
  thickness: 0.3
  appearance: {shade: 0.8574, texture_seed: 1209036223}
  passage: {shape: cube, y: -0.2089, z: 1.5628, size: 1.7528}
  mesh: meshes/wall_04.obj
- x: 25.9935
  thickness: 0.3
  appearance: {shade: 0.1654, texture_seed: 555383305}
  passage: {shape: sphere, y: -0.9226, z: 1.9924, size: 2.3931}
  mesh: meshes/wall_05.obj
- x: 31.8248
  thickness: 0.3
  appearance: {shade: 0.5864, texture_seed: 324757949}
  passage: {shape: sphere, y: 1.0996, z: 2.3387, size: 1.1297}
  mesh: meshes/wall_06.obj
- x: 36.509
  thickness: 0.3
  appearance: {shade: 0.2074, texture_seed: 2091107966}
  passage: {shape: cube, y: -0.8314, z: 1.7562, size: 1.2775}
  mesh: meshes/wall_07.obj
- x: 41.0166
  thickness: 0.3
  appearance: {shade: 0.6231, texture_seed: 502024519}
  passage: {shape: cube, y: 0.443, z: 2.5599, size: 2.2099}
  mesh: meshes/wall_08.obj
- x: 46.3326
  thickness: 0.3
  appearance: {shade: 0.2335, texture_seed: 1717557604}
  passage: {shape: cube, y: -0.1221, z: 1.3136, size: 1.9574}
  mesh: meshes/wall_09.obj
- x: 50.7237
  thickness: 0.3
  appearance: {shade: 0.82, texture_seed: 323519649}
  passage: {shape: sphere, y: -0.9642, z: 1.3163, size: 1.8115}
  mesh: meshes/wall_10.obj
- x: 54.3048
  thickness: 0.3
  appearance: {shade: 0.2266, texture_seed: 1200058308}
  passage: {shape: sphere, y: -1.4437, z: 2.6696, size: 1.4809}
  mesh: meshes/wall_11.obj
- x: 60.1202
  thickness: 0.3
  appearance: {shade: 0.6185, texture_seed: 1775200668}
  passage: {shape: sphere, y: -0.3005, z: 2.3997, size: 1.9413}
  mesh: meshes/wall_12.obj
- x: 66.1074
  thickness: 0.3
  appearance: {shade: 0.1234, texture_seed: 1990706698}
  passage: {shape: cube, y: 0.9779, z: 2.0997, size: 2.2392}
  mesh: meshes/wall_13.obj
