format_version: 1
name: level_071
seed: 4000
corridor: {length: 35.6506, width: 6.0, height: 4.0, shade: 0.4817}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.6506
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1398, texture_seed: 273771085}
  passage: {shape: sphere, y: 0.9041, z: 1.618, size: 2.3944}
  mesh: meshes/wall_00.obj
- x: 6.8215
  thickness: 0.3
  appearance: {shade: 0.6966, texture_seed: 915024055}
  passage: {shape: sphere, y: 0.0896, z: 2.0047, size: 1.6234}
  mesh: meshes/wall_01.obj
- x: 11.746
  thickness: 0.3
  appearance: {shade: 0.1729, texture_seed: 865181895}
  passage: {shape: cube, y: -0.2759, z: 2.7573, size: 1.7326}
  mesh: meshes/wall_02.obj
- x: 16.4156
  thickness: 0.3
  appearance: {shade: 0.7326, texture_seed: 900284465}
  passage: {shape: sphere, y: 0.151, z: 2.2755, size: 2.1982}
  mesh: meshes/wall_03.obj
- x: 21.0628
  thickness: 0.3
  appearance: {shade: 0.1737, texture_seed: 132140772}
  passage: {shape: cube, y: 0.5526, z: 1.7408, size: 1.6912}
  mesh: meshes/wall_04.obj
- x: 24.9883
  thickness: 0.3
  appearance: {shade: 0.7086, texture_seed: 1558977218}
  passage: {shape: sphere, y: 0.9973, z: 1.6275, size: 1.6738}
  mesh: meshes/wall_05.obj
- x: 29.3328
  thickness: 0.3
  appearance: {shade: 0.2895, texture_seed: 341977189}
  passage: {shape: cube, y: 0.0505, z: 1.435, size: 1.7436}
  mesh: meshes/wall_06.obj
- x: 33.1006
  thickness: 0.3
  appearance: {shade: 0.6173, texture_seed: 1534017736}
  passage: {shape: sphere, y: -0.6954, z: 1.3913, size: 1.8465}
  mesh: meshes/wall_07.obj
