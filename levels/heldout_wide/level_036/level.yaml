format_version: 1
name: level_036
seed: 5000
corridor: {length: 55.8235, width: 6.0, height: 4.0, shade: 0.4078}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 53.8235
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3501, texture_seed: 307903921}
  passage: {shape: sphere, y: 0.1053, z: 2.2659, size: 1.2817}
  mesh: meshes/wall_00.obj
- x: 9.2765
  thickness: 0.3
  appearance: {shade: 0.8197, texture_seed: 1851753427}
  passage: {shape: cube, y: -1.3763, z: 1.3657, size: 1.7001}
  mesh: meshes/wall_01.obj
- x: 13.5651
  thickness: 0.3
  appearance: {shade: 0.0972, texture_seed: 833520162}
  passage: {shape: cube, y: 0.9764, z: 2.2968, size: 1.3602}
  mesh: meshes/wall_02.obj
- x: 17.4199
  thickness: 0.3
  appearance: {shade: 0.7688, texture_seed: 609774565}
  passage: {shape: cube, y: 1.1883, z: 1.2678, size: 1.9892}
  mesh: meshes/wall_03.obj
- x: 22.2845
  thickness: 0.3
  appearance: {shade: 0.2342, texture_seed: 592341953}
  passage: {shape: sphere, y: -1.3346, z: 2.1718, size: 1.4067}
  mesh: meshes/wall_04.obj
- x: 26.098
  thickness: 0.3
  appearance: {shade: 0.798, texture_seed: 1775486473}
  passage: {shape: cube, y: -0.9834, z: 2.1424, size: 2.3255}
  mesh: meshes/wall_05.obj
- x: 31.3134
  thickness: 0.3
  appearance: {shade: 0.0942, texture_seed: 1990267373}
  passage: {shape: cube, y: -0.909, z: 1.8353, size: 1.8373}
  mesh: meshes/wall_06.obj
- x: 35.2042
  thickness: 0.3
  appearance: {shade: 0.7449, texture_seed: 1839475084}
  passage: {shape: cube, y: -0.8784, z: 1.5343, size: 1.2328}
  mesh: meshes/wall_07.obj
- x: 39.8528
  thickness: 0.3
  appearance: {shade: 0.0851, texture_seed: 1255631887}
  passage: {shape: sphere, y: -0.039, z: 2.0523, size: 1.2116}
  mesh: meshes/wall_08.obj
- x: 43.8183
  thickness: 0.3
  appearance: {shade: 0.608, texture_seed: 1011865357}
  passage: {shape: cube, y: 0.8857, z: 1.2785, size: 2.0257}
  mesh: meshes/wall_09.obj
- x: 48.4408
  thickness: 0.3
  appearance: {shade: 0.0832, texture_seed: 2102499619}
  passage: {shape: cube, y: -1.2426, z: 2.5852, size: 2.2685}
  mesh: meshes/wall_10.obj
- x: 53.2735
  thickness: 0.3
  appearance: {shade: 0.8936, texture_seed: 1876690889}
  passage: {shape: cube, y: 1.194, z: 2.7041, size: 1.8206}
  mesh: meshes/wall_11.obj
