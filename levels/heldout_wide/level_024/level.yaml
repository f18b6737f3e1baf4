format_version: 1
name: level_024
seed: 5000
corridor: {length: 37.9292, width: 6.0, height: 4.0, shade: 0.5793}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 35.9292
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2304, texture_seed: 297356884}
  passage: {shape: cube, y: -0.0969, z: 2.4011, size: 2.0759}
  mesh: meshes/wall_00.obj
- x: 8.4228
  thickness: 0.3
  appearance: {shade: 0.7588, texture_seed: 2131540738}
  passage: {shape: cube, y: 1.0024, z: 1.6629, size: 2.1233}
  mesh: meshes/wall_01.obj
- x: 13.8869
  thickness: 0.3
  appearance: {shade: 0.1819, texture_seed: 1606302817}
  passage: {shape: cube, y: 0.8598, z: 2.291, size: 1.3193}
  mesh: meshes/wall_02.obj
- x: 17.4483
  thickness: 0.3
  appearance: {shade: 0.6147, texture_seed: 799648238}
  passage: {shape: cube, y: -0.4447, z: 1.44, size: 1.3739}
  mesh: meshes/wall_03.obj
- x: 22.0975
  thickness: 0.3
  appearance: {shade: 0.3585, texture_seed: 2090302781}
  passage: {shape: sphere, y: 0.3395, z: 2.3187, size: 1.3392}
  mesh: meshes/wall_04.obj
- x: 26.0326
  thickness: 0.3
  appearance: {shade: 0.7145, texture_seed: 13667687}
  passage: {shape: sphere, y: 0.3256, z: 2.6065, size: 1.2101}
  mesh: meshes/wall_05.obj
- x: 31.74
  thickness: 0.3
  appearance: {shade: 0.2837, texture_seed: 2050564938}
  passage: {shape: sphere, y: -0.2087, z: 2.3315, size: 2.3469}
  mesh: meshes/wall_06.obj
- x: 35.3792
  thickness: 0.3
  appearance: {shade: 0.6867, texture_seed: 1660629115}
  passage: {shape: sphere, y: 1.2325, z: 2.0441, size: 1.2588}
  mesh: meshes/wall_07.obj
