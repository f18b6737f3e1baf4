format_version: 1
name: level_070
seed: 4000
corridor: {length: 31.0219, width: 6.0, height: 4.0, shade: 0.5616}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.0219
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1441, texture_seed: 581747136}
  passage: {shape: cube, y: 0.9252, z: 1.4835, size: 2.213}
  mesh: meshes/wall_00.obj
- x: 7.0771
  thickness: 0.3
  appearance: {shade: 0.8512, texture_seed: 102007608}
  passage: {shape: cube, y: 0.9249, z: 1.8892, size: 2.2568}
  mesh: meshes/wall_01.obj
- x: 10.89
  thickness: 0.3
  appearance: {shade: 0.1927, texture_seed: 1495695531}
  passage: {shape: cube, y: 0.3861, z: 2.4241, size: 1.7785}
  mesh: meshes/wall_02.obj
- x: 14.7944
  thickness: 0.3
  appearance: {shade: 0.5817, texture_seed: 1667165939}
  passage: {shape: sphere, y: -0.1037, z: 2.0654, size: 1.9407}
  mesh: meshes/wall_03.obj
- x: 18.8193
  thickness: 0.3
  appearance: {shade: 0.2264, texture_seed: 779367758}
  passage: {shape: cube, y: -0.5565, z: 1.7159, size: 1.8594}
  mesh: meshes/wall_04.obj
- x: 23.6935
  thickness: 0.3
  appearance: {shade: 0.7491, texture_seed: 1227369270}
  passage: {shape: cube, y: -0.1849, z: 2.3416, size: 2.2847}
  mesh: meshes/wall_05.obj
- x: 28.4719
  thickness: 0.3
  appearance: {shade: 0.1383, texture_seed: 1897024945}
  passage: {shape: cube, y: -0.0708, z: 2.5079, size: 2.1375}
  mesh: meshes/wall_06.obj
