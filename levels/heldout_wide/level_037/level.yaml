format_version: 1
name: level_037
seed: 5000
corridor: {length: 31.026, width: 6.0, height: 4.0, shade: 0.4271}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.026
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5964, texture_seed: 1982214868}
  passage: {shape: sphere, y: -1.4042, z: 2.2876, size: 2.1861}
  mesh: meshes/wall_00.obj
- x: 7.6017
  thickness: 0.3
  appearance: {shade: 0.2204, texture_seed: 1573168111}
  passage: {shape: cube, y: -0.1347, z: 2.2496, size: 1.7413}
  mesh: meshes/wall_01.obj
- x: 10.666
  thickness: 0.3
  appearance: {shade: 0.8299, texture_seed: 607801772}
  passage: {shape: sphere, y: -0.3653, z: 2.4409, size: 1.3549}
  mesh: meshes/wall_02.obj
- x: 16.4573
  thickness: 0.3
  appearance: {shade: 0.3229, texture_seed: 1577482733}
  passage: {shape: sphere, y: 0.5644, z: 2.6533, size: 1.6348}
  mesh: meshes/wall_03.obj
- x: 20.9456
  thickness: 0.3
  appearance: {shade: 0.6039, texture_seed: 53392107}
  passage: {shape: sphere, y: 1.1105, z: 2.1498, size: 1.4225}
  mesh: meshes/wall_04.obj
- x: 25.1396
  thickness: 0.3
  appearance: {shade: 0.2733, texture_seed: 1572011585}
  passage: {shape: cube, y: 0.5987, z: 2.2499, size: 1.1557}
  mesh: meshes/wall_05.obj
- x: 28.476
  thickness: 0.3
  appearance: {shade: 0.6005, texture_seed: 58851604}
  passage: {shape: sphere, y: -1.0236, z: 2.292, size: 2.0954}
  mesh: meshes/wall_06.obj
