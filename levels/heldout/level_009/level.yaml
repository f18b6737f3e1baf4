format_version: 1
name: level_009
seed: 4000
corridor: {length: 19.1136, width: 6.0, height: 4.0, shade: 0.4732}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 17.1136
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8443, texture_seed: 1526928552}
  passage: {shape: cube, y: 0.2489, z: 2.5234, size: 1.9066}
  mesh: meshes/wall_00.obj
- x: 8.4608
  thickness: 0.3
  appearance: {shade: 0.2526, texture_seed: 2061162083}
  passage: {shape: sphere, y: -0.482, z: 1.8412, size: 2.1407}
  mesh: meshes/wall_01.obj
- x: 12.6938
  thickness: 0.3
  appearance: {shade: 0.5876, texture_seed: 629233491}
  passage: {shape: sphere, y: -0.5771, z: 1.4186, size: 2.2822}
  mesh: meshes/wall_02.obj
- x: 16.5636
  thickness: 0.3
  appearance: {shade: 0.0949, texture_seed: 1034018512}
  passage: {shape: sphere, y: -1.1206, z: 2.1807, size: 1.6012}
  mesh: meshes/wall_03.obj
