format_version: 1
name: level_090
seed: 4000
corridor: {length: 26.6932, width: 6.0, height: 4.0, shade: 0.593}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.6932
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3356, texture_seed: 1117021316}
  passage: {shape: cube, y: 0.8719, z: 1.5993, size: 2.1622}
  mesh: meshes/wall_00.obj
- x: 8.1715
  thickness: 0.3
  appearance: {shade: 0.8432, texture_seed: 484853078}
  passage: {shape: sphere, y: 1.1751, z: 1.2177, size: 1.9659}
  mesh: meshes/wall_01.obj
- x: 12.6123
  thickness: 0.3
  appearance: {shade: 0.1355, texture_seed: 1826099764}
  passage: {shape: cube, y: 1.1872, z: 1.9106, size: 2.0139}
  mesh: meshes/wall_02.obj
- x: 16.6368
  thickness: 0.3
  appearance: {shade: 0.6632, texture_seed: 1417107798}
  passage: {shape: sphere, y: 1.3122, z: 2.3436, size: 1.7977}
  mesh: meshes/wall_03.obj
- x: 20.9467
  thickness: 0.3
  appearance: {shade: 0.2435, texture_seed: 1385818197}
  passage: {shape: cube, y: 0.252, z: 2.0681, size: 2.2062}
  mesh: meshes/wall_04.obj
- x: 24.1432
  thickness: 0.3
  appearance: {shade: 0.6416, texture_seed: 2027372100}
  passage: {shape: cube, y: 0.4967, z: 2.2062, size: 1.8579}
  mesh: meshes/wall_05.obj
