format_version: 1
name: level_193
seed: 5000
corridor: {length: 39.7934, width: 6.0, height: 4.0, shade: 0.6188}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 37.7934
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1746, texture_seed: 1327203742}
  passage: {shape: sphere, y: -0.9734, z: 1.6942, size: 1.782}
  mesh: meshes/wall_00.obj
- x: 9.5967
  thickness: 0.3
  appearance: {shade: 0.6674, texture_seed: 1118030071}
  passage: {shape: cube, y: -1.3442, z: 2.2134, size: 1.9975}
  mesh: meshes/wall_01.obj
- x: 14.0767
  thickness: 0.3
  appearance: {shade: 0.2361, texture_seed: 943542090}
  passage: {shape: sphere, y: 1.2639, z: 1.4631, size: 2.1494}
  mesh: meshes/wall_02.obj
- x: 18.2184
  thickness: 0.3
  appearance: {shade: 0.8122, texture_seed: 928288046}
  passage: {shape: sphere, y: 0.5707, z: 2.4663, size: 1.691}
  mesh: meshes/wall_03.obj
- x: 24.0552
  thickness: 0.3
  appearance: {shade: 0.2052, texture_seed: 996242161}
  passage: {shape: sphere, y: -1.0365, z: 2.0546, size: 2.0408}
  mesh: meshes/wall_04.obj
- x: 27.513
  thickness: 0.3
  appearance: {shade: 0.8024, texture_seed: 703527688}
  passage: {shape: cube, y: -0.5258, z: 1.4172, size: 2.2276}
  mesh: meshes/wall_05.obj
- x: 31.2548
  thickness: 0.3
  appearance: {shade: 0.224, texture_seed: 1499732944}
  passage: {shape: cube, y: 0.175, z: 1.2881, size: 1.4833}
  mesh: meshes/wall_06.obj
- x: 37.2434
  thickness: 0.3
  appearance: {shade: 0.8602, texture_seed: 1580420140}
  passage: {shape: sphere, y: 1.1533, z: 1.3385, size: 2.0057}
  mesh: meshes/wall_07.obj
