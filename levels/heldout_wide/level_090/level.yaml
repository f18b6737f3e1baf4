format_version: 1
name: level_090
seed: 5000
corridor: {length: 32.6654, width: 6.0, height: 4.0, shade: 0.5944}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.6654
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2064, texture_seed: 1604378740}
  passage: {shape: cube, y: -0.1513, z: 1.9428, size: 1.9443}
  mesh: meshes/wall_00.obj
- x: 6.8016
  thickness: 0.3
  appearance: {shade: 0.6771, texture_seed: 449934891}
  passage: {shape: cube, y: 0.6144, z: 1.207, size: 1.8075}
  mesh: meshes/wall_01.obj
- x: 10.9592
  thickness: 0.3
  appearance: {shade: 0.0901, texture_seed: 584732482}
  passage: {shape: cube, y: 1.0166, z: 1.6281, size: 1.5804}
  mesh: meshes/wall_02.obj
- x: 16.2769
  thickness: 0.3
  appearance: {shade: 0.785, texture_seed: 1565704442}
  passage: {shape: sphere, y: 0.977, z: 2.097, size: 2.2982}
  mesh: meshes/wall_03.obj
- x: 20.1888
  thickness: 0.3
  appearance: {shade: 0.2608, texture_seed: 767913467}
  passage: {shape: sphere, y: 1.4678, z: 2.713, size: 1.5793}
  mesh: meshes/wall_04.obj
- x: 24.3718
  thickness: 0.3
  appearance: {shade: 0.8798, texture_seed: 610273489}
  passage: {shape: cube, y: 1.2992, z: 2.386, size: 2.2824}
  mesh: meshes/wall_05.obj
- x: 30.1154
  thickness: 0.3
  appearance: {shade: 0.2877, texture_seed: 1062450475}
  passage: {shape: cube, y: 0.707, z: 1.3907, size: 1.6542}
  mesh: meshes/wall_06.obj
