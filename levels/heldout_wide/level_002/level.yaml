format_version: 1
name: level_002
seed: 5000
corridor: {length: 38.0539, width: 6.0, height: 4.0, shade: 0.5414}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 36.0539
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8439, texture_seed: 1061053877}
  passage: {shape: sphere, y: -0.9165, z: 1.4977, size: 1.2916}
  mesh: meshes/wall_00.obj
- x: 7.0568
  thickness: 0.3
  appearance: {shade: 0.1484, texture_seed: 1158837908}
  passage: {shape: cube, y: 0.4566, z: 1.4536, size: 1.2651}
  mesh: meshes/wall_01.obj
- x: 10.447
  thickness: 0.3
  appearance: {shade: 0.7253, texture_seed: 1989544146}
  passage: {shape: cube, y: -0.7112, z: 2.2622, size: 1.1933}
  mesh: meshes/wall_02.obj
- x: 15.3708
  thickness: 0.3
  appearance: {shade: 0.13, texture_seed: 1358437433}
  passage: {shape: cube, y: 0.0672, z: 1.8833, size: 1.4462}
  mesh: meshes/wall_03.obj
- x: 18.9333
  thickness: 0.3
  appearance: {shade: 0.8274, texture_seed: 42580217}
  passage: {shape: cube, y: 1.4234, z: 1.6172, size: 2.3215}
  mesh: meshes/wall_04.obj
- x: 22.1474
  thickness: 0.3
  appearance: {shade: 0.3422, texture_seed: 543130967}
  passage: {shape: cube, y: 0.3283, z: 1.2128, size: 1.7768}
  mesh: meshes/wall_05.obj
- x: 27.6731
  thickness: 0.3
  appearance: {shade: 0.6654, texture_seed: 3080116}
  passage: {shape: cube, y: -0.3721, z: 2.0267, size: 1.0573}
  mesh: meshes/wall_06.obj
- x: 31.336
  thickness: 0.3
  appearance: {shade: 0.159, texture_seed: 901317598}
  passage: {shape: cube, y: -1.3194, z: 2.4278, size: 1.9167}
  mesh: meshes/wall_07.obj
- x: 35.5039
  thickness: 0.3
  appearance: {shade: 0.7363, texture_seed: 1480980591}
  passage: {shape: sphere, y: 0.5119, z: 1.5426, size: 1.5974}
  mesh: meshes/wall_08.obj
