format_version: 1
name: level_168
seed: 5000
corridor: {length: 59.1336, width: 6.0, height: 4.0, shade: 0.4049}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 57.1336
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0873, texture_seed: 999468051}
  passage: {shape: cube, y: -0.7882, z: 1.6009, size: 1.7938}
  mesh: meshes/wall_00.obj
- x: 6.8012
  thickness: 0.3
  appearance: {shade: 0.8545, texture_seed: 924267373}
  passage: {shape: cube, y: -0.8045, z: 1.3081, size: 1.148}
  mesh: meshes/wall_01.obj
- x: 11.198
  thickness: 0.3
  appearance: {shade: 0.1125, texture_seed: 20883373}
  passage: {shape: sphere, y: 0.9023, z: 1.8035, size: 2.2757}
  mesh: meshes/wall_02.obj
- x: 15.8615
  thickness: 0.3
  appearance: {shade: 0.8723, texture_seed: 1131983924}
  passage: {shape: sphere, y: 1.414, z: 1.7563, size: 1.288}
  mesh: meshes/wall_03.obj
- x: 20.192
  thickness: 0.3
  appearance: {shade: 0.0867, texture_seed: 1804373900}
  passage: {shape: sphere, y: -0.385, z: 2.4533, size: 1.0537}
  mesh: meshes/wall_04.obj
- x: 24.4462
  thickness: 0.3
  appearance: {shade: 0.8208, texture_seed: 1577176685}
  passage: {shape: cube, y: -0.3599, z: 2.291, size: 2.3738}
  mesh: meshes/wall_05.obj
- x: 27.6707
  thickness: 0.3
  appearance: {shade: 0.1592, texture_seed: 1418215504}
  passage: {shape: sphere, y: 0.8582, z: 1.3733, size: 1.2271}
  mesh: meshes/wall_06.obj
- x: 30.7895
  thickness: 0.3
  appearance: {shade: 0.7374, texture_seed: 1861457347}
  passage: {shape: sphere, y: -0.7802, z: 1.7676, size: 2.1253}
  mesh: meshes/wall_07.obj
- x: 34.3303
  thickness: 0.3
  appearance: {shade: 0.3288, texture_seed: 1439758548}
  passage: {shape: cube, y: -1.143, z: 1.6557, size: 1.8615}
  mesh: meshes/wall_08.obj
- x: 37.8669
  thickness: 0.3
  appearance: {shade: 0.6268, texture_seed: 1051986959}
  passage: {shape: cube, y: 0.3449, z: 1.8961, size: 1.6179}
  mesh: meshes/wall_09.obj
- x: 41.4344
  thickness: 0.3
  appearance: {shade: 0.3237, texture_seed: 1799291642}
  passage: {shape: sphere, y: -0.0009, z: 1.5954, size: 1.117}
  mesh: meshes/wall_10.obj
- x: 47.4265
  thickness: 0.3
  appearance: {shade: 0.7339, texture_seed: 512198976}
  passage: {shape: sphere, y: 0.6368, z: 2.4416, size: 2.2476}
  mesh: meshes/wall_11.obj
- x: 52.9436
  thickness: 0.3
  appearance: {shade: 0.3347, texture_seed: 1713221600}
  passage: {shape: cube, y: 0.1427, z: 2.2264, size: 1.1566}
  mesh: meshes/wall_12.obj
- x: 56.5836
  thickness: 0.3
  appearance: {shade: 0.6269, texture_seed: 1079241128}
  passage: {shape: cube, y: 0.9613, z: 1.5132, size: 1.6129}
  mesh: meshes/wall_13.obj
