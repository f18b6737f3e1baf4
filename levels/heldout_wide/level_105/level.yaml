format_version: 1
name: level_105
seed: 5000
corridor: {length: 39.3206, width: 6.0, height: 4.0, shade: 0.5543}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 37.3206
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.086, texture_seed: 1163709008}
  passage: {shape: sphere, y: 0.5521, z: 1.6412, size: 1.7606}
  mesh: meshes/wall_00.obj
- x: 7.2677
  thickness: 0.3
  appearance: {shade: 0.6639, texture_seed: 361441613}
  passage: {shape: sphere, y: -0.704, z: 1.8282, size: 1.6635}
  mesh: meshes/wall_01.obj
- x: 10.5321
  thickness: 0.3
  appearance: {shade: 0.2223, texture_seed: 1714808896}
  passage: {shape: cube, y: 0.9895, z: 1.5404, size: 2.0092}
  mesh: meshes/wall_02.obj
- x: 15.4387
  thickness: 0.3
  appearance: {shade: 0.8779, texture_seed: 725510593}
  passage: {shape: sphere, y: -1.1945, z: 1.3702, size: 2.0328}
  mesh: meshes/wall_03.obj
- x: 19.0081
  thickness: 0.3
  appearance: {shade: 0.3027, texture_seed: 966237685}
  passage: {shape: sphere, y: -1.1962, z: 1.5255, size: 1.7119}
  mesh: meshes/wall_04.obj
- x: 24.478
  thickness: 0.3
  appearance: {shade: 0.7181, texture_seed: 888791794}
  passage: {shape: sphere, y: 0.5575, z: 2.3675, size: 1.4769}
  mesh: meshes/wall_05.obj
- x: 28.6502
  thickness: 0.3
  appearance: {shade: 0.2145, texture_seed: 683822323}
  passage: {shape: sphere, y: 0.605, z: 2.326, size: 1.0644}
  mesh: meshes/wall_06.obj
- x: 32.7592
  thickness: 0.3
  appearance: {shade: 0.6426, texture_seed: 2047126712}
  passage: {shape: sphere, y: -0.5404, z: 2.6099, size: 1.9985}
  mesh: meshes/wall_07.obj
- x: 36.7706
  thickness: 0.3
  appearance: {shade: 0.125, texture_seed: 296756477}
  passage: {shape: cube, y: -0.8261, z: 2.7209, size: 1.8883}
  mesh: meshes/wall_08.obj
