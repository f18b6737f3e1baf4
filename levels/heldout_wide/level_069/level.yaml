format_version: 1
name: level_069
seed: 5000
corridor: {length: 49.6642, width: 6.0, height: 4.0, shade: 0.5747}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.6642
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2449, texture_seed: 572656620}
  passage: {shape: sphere, y: -1.1528, z: 2.6248, size: 2.1317}
  mesh: meshes/wall_00.obj
- x: 8.4881
  thickness: 0.3
  appearance: {shade: 0.7554, texture_seed: 673014909}
  passage: {shape: sphere, y: -1.3469, z: 2.5078, size: 2.3749}
  mesh: meshes/wall_01.obj
- x: 12.1075
  thickness: 0.3
  appearance: {shade: 0.2521, texture_seed: 1166510172}
  passage: {shape: sphere, y: 0.2025, z: 2.6401, size: 2.015}
  mesh: meshes/wall_02.obj
- x: 16.0353
  thickness: 0.3
  appearance: {shade: 0.7365, texture_seed: 1442450576}
  passage: {shape: sphere, y: 1.0762, z: 1.4718, size: 1.7749}
  mesh: meshes/wall_03.obj
- x: 19.2094
  thickness: 0.3
  appearance: {shade: 0.3192, texture_seed: 1288191260}
  passage: {shape: cube, y: -1.2135, z: 2.0581, size: 1.7465}
  mesh: meshes/wall_04.obj
- x: 24.3949
  thickness: 0.3
  appearance: {shade: 0.6802, texture_seed: 1546431298}
  passage: {shape: cube, y: 0.9913, z: 1.7986, size: 1.3088}
  mesh: meshes/wall_05.obj
- x: 27.4355
  thickness: 0.3
  appearance: {shade: 0.1175, texture_seed: 68228781}
  passage: {shape: cube, y: 1.1108, z: 1.8902, size: 2.3997}
  mesh: meshes/wall_06.obj
- x: 31.0615
  thickness: 0.3
  appearance: {shade: 0.6536, texture_seed: 1567637738}
  passage: {shape: sphere, y: 0.1849, z: 2.029, size: 1.0745}
  mesh: meshes/wall_07.obj
- x: 36.5612
  thickness: 0.3
  appearance: {shade: 0.0855, texture_seed: 522631875}
  passage: {shape: cube, y: 0.8802, z: 2.435, size: 2.0659}
  mesh: meshes/wall_08.obj
- x: 42.4161
  thickness: 0.3
  appearance: {shade: 0.7156, texture_seed: 989199094}
  passage: {shape: sphere, y: -0.3608, z: 1.342, size: 1.4797}
  mesh: meshes/wall_09.obj
- x: 47.1142
  thickness: 0.3
  appearance: {shade: 0.2992, texture_seed: 1970572564}
  passage: {shape: sphere, y: -0.4251, z: 1.445, size: 2.3497}
  mesh: meshes/wall_10.obj
