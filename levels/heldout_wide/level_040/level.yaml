format_version: 1
name: level_040
seed: 5000
corridor: {length: 20.6115, width: 6.0, height: 4.0, shade: 0.5254}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.6115
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2782, texture_seed: 209707472}
  passage: {shape: cube, y: -0.7213, z: 2.0263, size: 2.2771}
  mesh: meshes/wall_00.obj
- x: 6.956
  thickness: 0.3
  appearance: {shade: 0.7724, texture_seed: 1235518297}
  passage: {shape: sphere, y: -0.0162, z: 2.0467, size: 1.381}
  mesh: meshes/wall_01.obj
- x: 12.7655
  thickness: 0.3
  appearance: {shade: 0.3586, texture_seed: 1100635858}
  passage: {shape: sphere, y: -0.7458, z: 2.7527, size: 1.0524}
  mesh: meshes/wall_02.obj
- x: 18.0615
  thickness: 0.3
  appearance: {shade: 0.7063, texture_seed: 1995173241}
  passage: {shape: cube, y: 1.0222, z: 1.5712, size: 1.3436}
  mesh: meshes/wall_03.obj
