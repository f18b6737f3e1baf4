format_version: 1
name: level_006
seed: 5000
corridor: {length: 37.2506, width: 6.0, height: 4.0, shade: 0.627}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 35.2506
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8993, texture_seed: 2073144096}
  passage: {shape: sphere, y: 1.0348, z: 2.7562, size: 1.445}
  mesh: meshes/wall_00.obj
- x: 8.3601
  thickness: 0.3
  appearance: {shade: 0.0854, texture_seed: 1690613341}
  passage: {shape: cube, y: -0.3558, z: 2.3121, size: 1.4948}
  mesh: meshes/wall_01.obj
- x: 13.2779
  thickness: 0.3
  appearance: {shade: 0.6976, texture_seed: 811695984}
  passage: {shape: sphere, y: -0.2197, z: 1.8847, size: 2.1346}
  mesh: meshes/wall_02.obj
- x: 18.2133
  thickness: 0.3
  appearance: {shade: 0.2785, texture_seed: 1605054846}
  passage: {shape: sphere, y: 0.294, z: 1.7604, size: 1.7092}
  mesh: meshes/wall_03.obj
- x: 23.049
  thickness: 0.3
  appearance: {shade: 0.6397, texture_seed: 1669807565}
  passage: {shape: cube, y: 0.2607, z: 1.7247, size: 1.0795}
  mesh: meshes/wall_04.obj
- x: 28.7415
  thickness: 0.3
  appearance: {shade: 0.1018, texture_seed: 2009940816}
  passage: {shape: sphere, y: -1.3133, z: 1.4544, size: 1.9188}
  mesh: meshes/wall_05.obj
- x: 34.7006
  thickness: 0.3
  appearance: {shade: 0.7566, texture_seed: 2129025467}
  passage: {shape: cube, y: 0.1311, z: 1.4499, size: 1.263}
  mesh: meshes/wall_06.obj
