format_version: 1
name: level_079
seed: 4000
corridor: {length: 22.3763, width: 6.0, height: 4.0, shade: 0.4055}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.3763
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7576, texture_seed: 738900879}
  passage: {shape: cube, y: 1.3983, z: 1.9492, size: 2.2007}
  mesh: meshes/wall_00.obj
- x: 8.0594
  thickness: 0.3
  appearance: {shade: 0.153, texture_seed: 800067392}
  passage: {shape: cube, y: 0.491, z: 1.7313, size: 2.1038}
  mesh: meshes/wall_01.obj
- x: 12.1142
  thickness: 0.3
  appearance: {shade: 0.8694, texture_seed: 1587662048}
  passage: {shape: sphere, y: 1.2308, z: 1.9665, size: 1.7783}
  mesh: meshes/wall_02.obj
- x: 15.4036
  thickness: 0.3
  appearance: {shade: 0.2908, texture_seed: 1155083259}
  passage: {shape: sphere, y: 0.9512, z: 1.6921, size: 1.9278}
  mesh: meshes/wall_03.obj
- x: 19.8263
  thickness: 0.3
  appearance: {shade: 0.8475, texture_seed: 293670178}
  passage: {shape: cube, y: -0.2361, z: 1.4129, size: 2.1547}
  mesh: meshes/wall_04.obj
