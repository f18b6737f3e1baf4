format_version: 1
name: level_039
seed: 5000
corridor: {length: 29.0489, width: 6.0, height: 4.0, shade: 0.495}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.0489
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2156, texture_seed: 1623291178}
  passage: {shape: sphere, y: -1.1112, z: 2.5537, size: 1.5097}
  mesh: meshes/wall_00.obj
- x: 7.9683
  thickness: 0.3
  appearance: {shade: 0.7701, texture_seed: 170703550}
  passage: {shape: cube, y: 1.0556, z: 2.7267, size: 1.6449}
  mesh: meshes/wall_01.obj
- x: 12.1246
  thickness: 0.3
  appearance: {shade: 0.308, texture_seed: 933356147}
  passage: {shape: sphere, y: 0.4631, z: 2.1678, size: 2.1008}
  mesh: meshes/wall_02.obj
- x: 16.6979
  thickness: 0.3
  appearance: {shade: 0.8413, texture_seed: 1613741194}
  passage: {shape: sphere, y: -1.3305, z: 1.6384, size: 1.0923}
  mesh: meshes/wall_03.obj
- x: 19.7182
  thickness: 0.3
  appearance: {shade: 0.1546, texture_seed: 1712260883}
  passage: {shape: cube, y: 0.6485, z: 1.7714, size: 2.1462}
  mesh: meshes/wall_04.obj
- x: 23.4633
  thickness: 0.3
  appearance: {shade: 0.794, texture_seed: 976299906}
  passage: {shape: cube, y: -1.1317, z: 1.4663, size: 1.3844}
  mesh: meshes/wall_05.obj
- x: 26.4989
  thickness: 0.3
  appearance: {shade: 0.2473, texture_seed: 1892245906}
  passage: {shape: cube, y: -0.4143, z: 1.2435, size: 1.4535}
  mesh: meshes/wall_06.obj
