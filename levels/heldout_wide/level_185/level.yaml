format_version: 1
name: level_185
seed: 5000
corridor: {length: 40.3827, width: 6.0, height: 4.0, shade: 0.5123}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 38.3827
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1662, texture_seed: 1192763214}
  passage: {shape: cube, y: -0.9401, z: 2.5671, size: 2.1628}
  mesh: meshes/wall_00.obj
- x: 8.0466
  thickness: 0.3
  appearance: {shade: 0.5836, texture_seed: 917666718}
  passage: {shape: sphere, y: 0.1325, z: 1.8045, size: 1.4203}
  mesh: meshes/wall_01.obj
- x: 13.8389
  thickness: 0.3
  appearance: {shade: 0.1968, texture_seed: 475226583}
  passage: {shape: sphere, y: 1.2611, z: 2.4157, size: 1.4812}
  mesh: meshes/wall_02.obj
- x: 19.7052
  thickness: 0.3
  appearance: {shade: 0.7922, texture_seed: 1483245486}
  passage: {shape: cube, y: 1.156, z: 2.5788, size: 1.288}
  mesh: meshes/wall_03.obj
- x: 23.0393
  thickness: 0.3
  appearance: {shade: 0.1826, texture_seed: 1653393974}
  passage: {shape: sphere, y: -0.3897, z: 1.6757, size: 2.311}
  mesh: meshes/wall_04.obj
- x: 28.9877
  thickness: 0.3
  appearance: {shade: 0.6505, texture_seed: 427723749}
  passage: {shape: cube, y: 1.2379, z: 2.2059, size: 1.4263}
  mesh: meshes/wall_05.obj
- x: 32.2385
  thickness: 0.3
  appearance: {shade: 0.156, texture_seed: 643294054}
  passage: {shape: sphere, y: 0.1847, z: 1.8442, size: 1.1449}
  mesh: meshes/wall_06.obj
- x: 37.8327
  thickness: 0.3
  appearance: {shade: 0.6602, texture_seed: 892469657}
  passage: {shape: sphere, y: -0.3882, z: 1.2517, size: 1.8231}
  mesh: meshes/wall_07.obj
