format_version: 1
name: level_092
seed: 5000
corridor: {length: 67.3063, width: 6.0, height: 4.0, shade: 0.6683}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 65.3063
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.895, texture_seed: 975841039}
  passage: {shape: cube, y: 0.8546, z: 2.7799, size: 1.1188}
  mesh: meshes/wall_00.obj
- x: 9.219
  thickness: 0.3
  appearance: {shade: 0.2488, texture_seed: 538595020}
  passage: {shape: sphere, y: 1.4375, z: 2.629, size: 2.1264}
  mesh: meshes/wall_01.obj
- x: 12.6906
  thickness: 0.3
  appearance: {shade: 0.8131, texture_seed: 191444904}
  passage: {shape: sphere, y: 1.3108, z: 2.5513, size: 2.3842}
  mesh: meshes/wall_02.obj
- x: 16.4309
  thickness: 0.3
  appearance: {shade: 0.1064, texture_seed: 1255798823}
  passage: {shape: sphere, y: 0.8241, z: 2.4485, size: 2.1818}
  mesh: meshes/wall_03.obj
- x: 20.1499
  thickness: 0.3
  appearance: {shade: 0.6819, texture_seed: 1262849907}
  passage: {shape: sphere, y: -1.1824, z: 2.333, size: 1.4947}
  mesh: meshes/wall_04.obj
- x: 23.3398
  thickness: 0.3
  appearance: {shade: 0.2531, texture_seed: 1415376593}
  passage: {shape: cube, y: 1.0665, z: 2.7689, size: 1.7601}
  mesh: meshes/wall_05.obj
- x: 27.5513
  thickness: 0.3
  appearance: {shade: 0.603, texture_seed: 542523537}
  passage: {shape: sphere, y: 0.3928, z: 2.0336, size: 1.1892}
  mesh: meshes/wall_06.obj
- x: 31.3185
  thickness: 0.3
  appearance: {shade: 0.2008, texture_seed: 1815552921}
  passage: {shape: cube, y: -0.5556, z: 1.4856, size: 1.5136}
  mesh: meshes/wall_07.obj
- x: 35.9033
  thickness: 0.3
  appearance: {shade: 0.8582, texture_seed: 646463702}
  passage: {shape: cube, y: -0.2243, z: 2.2916, size: 2.3979}
  mesh: meshes/wall_08.obj
- x: 41.4515
  thickness: 0.3
  appearance: {shade: 0.2355, texture_seed: 1442667678}
  passage: {shape: sphere, y: -0.1618, z: 2.6644, size: 1.2946}
  mesh: meshes/wall_09.obj
- x: 45.4257
  thickness: 0.3
  appearance: {shade: 0.8839, texture_seed: 1974955492}
  passage: {shape: cube, y: -1.1738, z: 1.7514, size: 1.3305}
  mesh: meshes/wall_10.obj
- x: 48.749
  thickness: 0.3
  appearance: {shade: 0.3235, texture_seed: 1936164842}
  passage: {shape: sphere, y: 1.2069, z: 1.7869, size: 2.3106}
  mesh: meshes/wall_11.obj
- x: 54.4612
  thickness: 0.3
  appearance: {shade: 0.7959, texture_seed: 1379904896}
  passage: {shape: sphere, y: 1.226, z: 2.302, size: 1.1983}
  mesh: meshes/wall_12.obj
- x: 58.9215
  thickness: 0.3
  appearance: {shade: 0.1773, texture_seed: 915400317}
  passage: {shape: cube, y: 0.5187, z: 1.9601, size: 1.5429}
  mesh: meshes/wall_13.obj
- x: 64.7563
  thickness: 0.3
  appearance: {shade: 0.8402, texture_seed: 117490969}
  passage: {shape: cube, y: 1.074, z: 1.4828, size: 2.3734}
  mesh: meshes/wall_14.obj
