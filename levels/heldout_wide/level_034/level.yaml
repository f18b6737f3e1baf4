format_version: 1
name: level_034
seed: 5000
corridor: {length: 34.3834, width: 6.0, height: 4.0, shade: 0.4458}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.3834
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2665, texture_seed: 2045723963}
  passage: {shape: cube, y: 0.394, z: 1.8975, size: 2.0205}
  mesh: meshes/wall_00.obj
- x: 7.8919
  thickness: 0.3
  appearance: {shade: 0.8127, texture_seed: 1286572073}
  passage: {shape: cube, y: 0.7777, z: 2.0105, size: 2.2674}
  mesh: meshes/wall_01.obj
- x: 13.6807
  thickness: 0.3
  appearance: {shade: 0.2507, texture_seed: 1296232064}
  passage: {shape: sphere, y: -0.2672, z: 1.4352, size: 1.6768}
  mesh: meshes/wall_02.obj
- x: 18.4281
  thickness: 0.3
  appearance: {shade: 0.8852, texture_seed: 5952011}
  passage: {shape: sphere, y: -1.1424, z: 2.581, size: 2.1965}
  mesh: meshes/wall_03.obj
- x: 23.7845
  thickness: 0.3
  appearance: {shade: 0.1832, texture_seed: 203657344}
  passage: {shape: cube, y: -0.4922, z: 1.6741, size: 1.2643}
  mesh: meshes/wall_04.obj
- x: 27.5831
  thickness: 0.3
  appearance: {shade: 0.594, texture_seed: 1970469517}
  passage: {shape: cube, y: 1.3434, z: 1.2242, size: 1.5798}
  mesh: meshes/wall_05.obj
- x: 31.8334
  thickness: 0.3
  appearance: {shade: 0.1146, texture_seed: 1633858182}
  passage: {shape: cube, y: 1.1887, z: 2.215, size: 1.6392}
  mesh: meshes/wall_06.obj
