format_version: 1
name: level_151
seed: 5000
corridor: {length: 21.0675, width: 6.0, height: 4.0, shade: 0.6694}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.0675
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7071, texture_seed: 347330483}
  passage: {shape: sphere, y: -0.35, z: 2.4789, size: 2.0685}
  mesh: meshes/wall_00.obj
- x: 7.1286
  thickness: 0.3
  appearance: {shade: 0.1585, texture_seed: 1339224465}
  passage: {shape: sphere, y: -1.3776, z: 2.0341, size: 2.2305}
  mesh: meshes/wall_01.obj
- x: 10.4907
  thickness: 0.3
  appearance: {shade: 0.7468, texture_seed: 882448038}
  passage: {shape: cube, y: -0.895, z: 1.5073, size: 1.3213}
  mesh: meshes/wall_02.obj
- x: 15.223
  thickness: 0.3
  appearance: {shade: 0.2005, texture_seed: 317150848}
  passage: {shape: sphere, y: -0.7226, z: 2.1205, size: 2.0934}
  mesh: meshes/wall_03.obj
- x: 18.5175
  thickness: 0.3
  appearance: {shade: 0.6396, texture_seed: 1328097009}
  passage: {shape: cube, y: -0.5353, z: 1.7975, size: 1.7035}
  mesh: meshes/wall_04.obj
