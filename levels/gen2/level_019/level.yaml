format_version: 1
name: level_019
seed: 3000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2011, texture_seed: 17031661}
  passage: {shape: sphere, y: 1.3724, z: 1.6532, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6899, texture_seed: 1385944569}
  passage: {shape: sphere, y: 1.3414, z: 1.3968, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.1508, texture_seed: 1126817087}
  passage: {shape: sphere, y: 1.0871, z: 1.6664, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.6332, texture_seed: 1155152823}
  passage: {shape: sphere, y: 1.0512, z: 1.3906, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.3118, texture_seed: 1088168549}
  passage: {shape: sphere, y: 0.6581, z: 1.5733, size: 2.0}
  mesh: meshes/wall_04.obj
