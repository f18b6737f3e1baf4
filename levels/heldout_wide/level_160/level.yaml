format_version: 1
name: level_160
seed: 5000
corridor: {length: 65.4736, width: 6.0, height: 4.0, shade: 0.6186}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.4736
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6033, texture_seed: 471748101}
  passage: {shape: cube, y: -0.9972, z: 1.4705, size: 2.3375}
  mesh: meshes/wall_00.obj
- x: 9.0393
  thickness: 0.3
  appearance: {shade: 0.1859, texture_seed: 1120409351}
  passage: {shape: cube, y: 0.8752, z: 1.6085, size: 1.445}
  mesh: meshes/wall_01.obj
- x: 13.0218
  thickness: 0.3
  appearance: {shade: 0.618, texture_seed: 1783289267}
  passage: {shape: cube, y: 0.4644, z: 1.8513, size: 1.7858}
  mesh: meshes/wall_02.obj
- x: 18.0111
  thickness: 0.3
  appearance: {shade: 0.1888, texture_seed: 644611412}
  passage: {shape: sphere, y: 1.0486, z: 2.7945, size: 1.3188}
  mesh: meshes/wall_03.obj
- x: 21.6635
  thickness: 0.3
  appearance: {shade: 0.6494, texture_seed: 1531921215}
  passage: {shape: sphere, y: -0.0217, z: 2.0674, size: 1.3341}
  mesh: meshes/wall_04.obj
- x: 25.7192
  thickness: 0.3
  appearance: {shade: 0.2716, texture_seed: 1325080011}
  passage: {shape: cube, y: 0.897, z: 1.8437, size: 1.5633}
  mesh: meshes/wall_05.obj
- x: 31.127
  thickness: 0.3
  appearance: {shade: 0.7052, texture_seed: 790445696}
  passage: {shape: cube, y: -1.1587, z: 1.2822, size: 2.0568}
  mesh: meshes/wall_06.obj
- x: 35.3421
  thickness: 0.3
  appearance: {shade: 0.2681, texture_seed: 1859120960}
  passage: {shape: cube, y: 0.1613, z: 1.8787, size: 1.4118}
  mesh: meshes/wall_07.obj
- x: 39.5181
  thickness: 0.3
  appearance: {shade: 0.8071, texture_seed: 1326909644}
  passage: {shape: sphere, y: -0.1681, z: 2.278, size: 2.3539}
  mesh: meshes/wall_08.obj
- x: 43.6559
  thickness: 0.3
  appearance: {shade: 0.0996, texture_seed: 1984778013}
  passage: {shape: sphere, y: 0.1524, z: 2.6019, size: 2.3333}
  mesh: meshes/wall_09.obj
- x: 48.1149
  thickness: 0.3
  appearance: {shade: 0.7086, texture_seed: 1016012436}
  passage: {shape: cube, y: -0.4024, z: 2.0854, size: 1.5264}
  mesh: meshes/wall_10.obj
- x: 53.538
  thickness: 0.3
  appearance: {shade: 0.1349, texture_seed: 1908118108}
  passage: {shape: sphere, y: 1.118, z: 2.3819, size: 2.1453}
  mesh: meshes/wall_11.obj
- x: 57.5618
  thickness: 0.3
  appearance: {shade: 0.7772, texture_seed: 925032925}
  passage: {shape: sphere, y: -1.1829, z: 1.4475, size: 2.119}
  mesh: meshes/wall_12.obj
- x: 62.9236
  thickness: 0.3
  appearance: {shade: 0.3241, texture_seed: 1907750811}
  passage: {shape: sphere, y: 1.1332, z: 1.2544, size: 2.0158}
  mesh: meshes/wall_13.obj
