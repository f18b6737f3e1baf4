format_version: 1
name: level_073
seed: 5000
corridor: {length: 34.5009, width: 6.0, height: 4.0, shade: 0.5852}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.5009
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.747, texture_seed: 1312901156}
  passage: {shape: cube, y: 0.9619, z: 1.8185, size: 2.2586}
  mesh: meshes/wall_00.obj
- x: 9.3534
  thickness: 0.3
  appearance: {shade: 0.2273, texture_seed: 290707563}
  passage: {shape: sphere, y: -1.3741, z: 1.6186, size: 1.2366}
  mesh: meshes/wall_01.obj
- x: 14.525
  thickness: 0.3
  appearance: {shade: 0.8278, texture_seed: 1626443535}
  passage: {shape: sphere, y: -0.0897, z: 2.4913, size: 2.0601}
  mesh: meshes/wall_02.obj
- x: 18.6418
  thickness: 0.3
  appearance: {shade: 0.1204, texture_seed: 441418884}
  passage: {shape: cube, y: -0.038, z: 1.2306, size: 1.4784}
  mesh: meshes/wall_03.obj
- x: 21.9718
  thickness: 0.3
  appearance: {shade: 0.5946, texture_seed: 2125265425}
  passage: {shape: cube, y: 0.2446, z: 1.5925, size: 1.0582}
  mesh: meshes/wall_04.obj
- x: 27.7018
  thickness: 0.3
  appearance: {shade: 0.3164, texture_seed: 1686268089}
  passage: {shape: cube, y: -1.2721, z: 2.0524, size: 1.8165}
  mesh: meshes/wall_05.obj
- x: 31.9509
  thickness: 0.3
  appearance: {shade: 0.657, texture_seed: 1877171563}
  passage: {shape: sphere, y: 1.0884, z: 2.6757, size: 1.9174}
  mesh: meshes/wall_06.obj
