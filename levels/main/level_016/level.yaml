format_version: 1
name: level_016
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1472, texture_seed: 23507002}
  passage: {shape: cube, y: 0.9836, z: 1.4121, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.671, texture_seed: 1536678012}
  passage: {shape: cube, y: 0.4807, z: 1.5811, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1468, texture_seed: 1458998179}
  passage: {shape: cube, y: 0.2948, z: 1.9707, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6512, texture_seed: 2126058027}
  passage: {shape: cube, y: 1.2883, z: 2.3924, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.277, texture_seed: 1994652845}
  passage: {shape: cube, y: 0.4895, z: 1.924, size: 2.0}
  mesh: meshes/wall_04.obj
