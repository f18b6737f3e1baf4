format_version: 1
name: level_102
seed: 5000
corridor: {length: 42.6199, width: 6.0, height: 4.0, shade: 0.5437}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 40.6199
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.081, texture_seed: 516415785}
  passage: {shape: cube, y: 0.2876, z: 2.4518, size: 1.4166}
  mesh: meshes/wall_00.obj
- x: 7.7735
  thickness: 0.3
  appearance: {shade: 0.7581, texture_seed: 522236933}
  passage: {shape: cube, y: -0.145, z: 1.8719, size: 1.543}
  mesh: meshes/wall_01.obj
- x: 12.2127
  thickness: 0.3
  appearance: {shade: 0.3512, texture_seed: 1602922452}
  passage: {shape: sphere, y: -0.9931, z: 2.1573, size: 1.5786}
  mesh: meshes/wall_02.obj
- x: 16.1868
  thickness: 0.3
  appearance: {shade: 0.6052, texture_seed: 1843295512}
  passage: {shape: sphere, y: -0.0188, z: 2.6789, size: 1.5547}
  mesh: meshes/wall_03.obj
- x: 20.6937
  thickness: 0.3
  appearance: {shade: 0.117, texture_seed: 1213298401}
  passage: {shape: cube, y: 0.5043, z: 1.3697, size: 1.3842}
  mesh: meshes/wall_04.obj
- x: 25.5897
  thickness: 0.3
  appearance: {shade: 0.8777, texture_seed: 1402516552}
  passage: {shape: sphere, y: 1.0541, z: 2.5842, size: 1.4098}
  mesh: meshes/wall_05.obj
- x: 28.7119
  thickness: 0.3
  appearance: {shade: 0.3217, texture_seed: 223988739}
  passage: {shape: cube, y: -0.9789, z: 2.6636, size: 1.1468}
  mesh: meshes/wall_06.obj
- x: 34.1059
  thickness: 0.3
  appearance: {shade: 0.6926, texture_seed: 1718548237}
  passage: {shape: sphere, y: 1.4303, z: 1.4307, size: 1.2289}
  mesh: meshes/wall_07.obj
- x: 40.0699
  thickness: 0.3
  appearance: {shade: 0.1295, texture_seed: 2137188551}
  passage: {shape: sphere, y: 1.2547, z: 1.5836, size: 2.0456}
  mesh: meshes/wall_08.obj
