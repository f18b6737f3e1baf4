format_version: 1
name: level_199
seed: 5000
corridor: {length: 68.2377, width: 6.0, height: 4.0, shade: 0.4699}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 66.2377
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2264, texture_seed: 1375382653}
  passage: {shape: sphere, y: 0.6393, z: 1.621, size: 1.1071}
  mesh: meshes/wall_00.obj
- x: 9.038
  thickness: 0.3
  appearance: {shade: 0.6307, texture_seed: 1978320988}
  passage: {shape: cube, y: -0.0962, z: 1.4275, size: 2.2267}
  mesh: meshes/wall_01.obj
- x: 14.9969
  thickness: 0.3
  appearance: {shade: 0.3401, texture_seed: 1532451551}
  passage: {shape: cube, y: -0.2567, z: 2.5571, size: 2.0371}
  mesh: meshes/wall_02.obj
- x: 18.5355
  thickness: 0.3
  appearance: {shade: 0.6057, texture_seed: 333708624}
  passage: {shape: sphere, y: 1.4983, z: 2.2154, size: 1.3817}
  mesh: meshes/wall_03.obj
- x: 22.2649
  thickness: 0.3
  appearance: {shade: 0.1853, texture_seed: 2073577684}
  passage: {shape: cube, y: 0.9514, z: 1.3608, size: 2.0915}
  mesh: meshes/wall_04.obj
- x: 26.8638
  thickness: 0.3
  appearance: {shade: 0.7977, texture_seed: 2047949633}
  passage: {shape: sphere, y: 0.1324, z: 2.4762, size: 1.3205}
  mesh: meshes/wall_05.obj
- x: 32.0821
  thickness: 0.3
  appearance: {shade: 0.1236, texture_seed: 1475833036}
  passage: {shape: sphere, y: -1.3696, z: 2.4512, size: 2.2083}
  mesh: meshes/wall_06.obj
- x: 36.2405
  thickness: 0.3
  appearance: {shade: 0.8879, texture_seed: 1275335941}
  passage: {shape: sphere, y: 1.2389, z: 2.6897, size: 1.2029}
  mesh: meshes/wall_07.obj
- x: 39.5524
  thickness: 0.3
  appearance: {shade: 0.1794, texture_seed: 1629916217}
  passage: {shape: sphere, y: -1.077, z: 1.3222, size: 2.2303}
  mesh: meshes/wall_08.obj
- x: 42.8822
  thickness: 0.3
  appearance: {shade: 0.8334, texture_seed: 968293737}
  passage: {shape: cube, y: 0.7989, z: 2.3238, size: 1.4421}
  mesh: meshes/wall_09.obj
- x: 46.5994
  thickness: 0.3
  appearance: {shade: 0.1046, texture_seed: 1499167582}
  passage: {shape: sphere, y: 0.5561, z: 2.5545, size: 1.9796}
  mesh: meshes/wall_10.obj
- x: 49.854
  thickness: 0.3
  appearance: {shade: 0.6314, texture_seed: 1508906056}
  passage: {shape: cube, y: -1.1358, z: 2.5768, size: 1.2341}
  mesh: meshes/wall_11.obj
- x: 54.9266
  thickness: 0.3
  appearance: {shade: 0.2921, texture_seed: 2041376675}
  passage: {shape: cube, y: 0.6279, z: 1.8552, size: 1.2011}
  mesh: meshes/wall_12.obj
- x: 60.3118
  thickness: 0.3
  appearance: {shade: 0.84, texture_seed: 1280364718}
  passage: {shape: cube, y: -0.0765, z: 1.8875, size: 1.3431}
  mesh: meshes/wall_13.obj
- x: 65.6877
  thickness: 0.3
  appearance: {shade: 0.1418, texture_seed: 1570536166}
  passage: {shape: cube, y: 0.0675, z: 1.7743, size: 1.3205}
  mesh: meshes/wall_14.obj
