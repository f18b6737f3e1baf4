format_version: 1
name: level_044
seed: 4000
corridor: {length: 32.2239, width: 6.0, height: 4.0, shade: 0.5765}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.2239
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6811, texture_seed: 772727079}
  passage: {shape: sphere, y: 1.2338, z: 1.5291, size: 1.821}
  mesh: meshes/wall_00.obj
- x: 7.0706
  thickness: 0.3
  appearance: {shade: 0.2097, texture_seed: 79475837}
  passage: {shape: cube, y: 1.2712, z: 1.6981, size: 2.3897}
  mesh: meshes/wall_01.obj
- x: 11.0058
  thickness: 0.3
  appearance: {shade: 0.8822, texture_seed: 1539478370}
  passage: {shape: sphere, y: 0.2385, z: 2.201, size: 2.3082}
  mesh: meshes/wall_02.obj
- x: 15.5924
  thickness: 0.3
  appearance: {shade: 0.1689, texture_seed: 990671119}
  passage: {shape: cube, y: -0.9345, z: 2.4203, size: 1.7745}
  mesh: meshes/wall_03.obj
- x: 19.8689
  thickness: 0.3
  appearance: {shade: 0.8149, texture_seed: 1843108121}
  passage: {shape: cube, y: -1.4029, z: 2.481, size: 1.6867}
  mesh: meshes/wall_04.obj
- x: 24.7556
  thickness: 0.3
  appearance: {shade: 0.3219, texture_seed: 2005701978}
  passage: {shape: cube, y: -1.3791, z: 2.2962, size: 2.3694}
  mesh: meshes/wall_05.obj
- x: 29.6739
  thickness: 0.3
  appearance: {shade: 0.8174, texture_seed: 885649136}
  passage: {shape: cube, y: -0.2076, z: 2.6916, size: 1.8352}
  mesh: meshes/wall_06.obj
