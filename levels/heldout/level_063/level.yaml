format_version: 1
name: level_063
seed: 4000
corridor: {length: 32.2378, width: 6.0, height: 4.0, shade: 0.5322}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.2378
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.232, texture_seed: 861971598}
  passage: {shape: sphere, y: 0.0235, z: 1.896, size: 2.3242}
  mesh: meshes/wall_00.obj
- x: 8.3493
  thickness: 0.3
  appearance: {shade: 0.6108, texture_seed: 286633254}
  passage: {shape: cube, y: -0.3938, z: 2.145, size: 2.035}
  mesh: meshes/wall_01.obj
- x: 13.3267
  thickness: 0.3
  appearance: {shade: 0.3588, texture_seed: 754147252}
  passage: {shape: cube, y: 0.2665, z: 1.4675, size: 2.3318}
  mesh: meshes/wall_02.obj
- x: 18.3124
  thickness: 0.3
  appearance: {shade: 0.5864, texture_seed: 782887242}
  passage: {shape: sphere, y: -0.3668, z: 1.9052, size: 2.1145}
  mesh: meshes/wall_03.obj
- x: 22.1324
  thickness: 0.3
  appearance: {shade: 0.2888, texture_seed: 439661007}
  passage: {shape: cube, y: -1.2273, z: 2.014, size: 1.8365}
  mesh: meshes/wall_04.obj
- x: 25.5489
  thickness: 0.3
  appearance: {shade: 0.8007, texture_seed: 1681428221}
  passage: {shape: cube, y: -1.0073, z: 1.5046, size: 1.6509}
  mesh: meshes/wall_05.obj
- x: 29.6878
  thickness: 0.3
  appearance: {shade: 0.1692, texture_seed: 1655768524}
  passage: {shape: sphere, y: -1.1048, z: 1.8635, size: 2.151}
  mesh: meshes/wall_06.obj
