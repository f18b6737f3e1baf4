format_version: 1
name: level_061
seed: 5000
corridor: {length: 47.0485, width: 6.0, height: 4.0, shade: 0.5881}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 45.0485
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8319, texture_seed: 1513210212}
  passage: {shape: sphere, y: 0.4336, z: 1.8901, size: 1.3909}
  mesh: meshes/wall_00.obj
- x: 8.9586
  thickness: 0.3
  appearance: {shade: 0.3373, texture_seed: 1359059569}
  passage: {shape: sphere, y: 1.4013, z: 2.4479, size: 1.634}
  mesh: meshes/wall_01.obj
- x: 13.5273
  thickness: 0.3
  appearance: {shade: 0.8591, texture_seed: 764527537}
  passage: {shape: sphere, y: 0.9585, z: 1.6773, size: 1.5375}
  mesh: meshes/wall_02.obj
- x: 16.5447
  thickness: 0.3
  appearance: {shade: 0.1513, texture_seed: 1830808982}
  passage: {shape: sphere, y: 1.1771, z: 1.9097, size: 1.3626}
  mesh: meshes/wall_03.obj
- x: 19.975
  thickness: 0.3
  appearance: {shade: 0.7776, texture_seed: 2129753041}
  passage: {shape: sphere, y: 0.1284, z: 1.7934, size: 1.7918}
  mesh: meshes/wall_04.obj
- x: 25.7707
  thickness: 0.3
  appearance: {shade: 0.1257, texture_seed: 1548042704}
  passage: {shape: sphere, y: 0.2868, z: 1.8919, size: 1.8632}
  mesh: meshes/wall_05.obj
- x: 30.9742
  thickness: 0.3
  appearance: {shade: 0.8221, texture_seed: 576044267}
  passage: {shape: sphere, y: 0.1335, z: 2.0378, size: 1.8971}
  mesh: meshes/wall_06.obj
- x: 35.4022
  thickness: 0.3
  appearance: {shade: 0.1538, texture_seed: 670991874}
  passage: {shape: sphere, y: 0.7121, z: 1.6527, size: 1.2648}
  mesh: meshes/wall_07.obj
- x: 38.9581
  thickness: 0.3
  appearance: {shade: 0.8213, texture_seed: 36912395}
  passage: {shape: sphere, y: 0.8453, z: 1.9487, size: 1.9323}
  mesh: meshes/wall_08.obj
- x: 44.4985
  thickness: 0.3
  appearance: {shade: 0.294, texture_seed: 405625294}
  passage: {shape: cube, y: 0.652, z: 1.9928, size: 2.1346}
  mesh: meshes/wall_09.obj
