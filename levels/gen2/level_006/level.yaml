format_version: 1
name: level_006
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
  appearance: {shade: 0.2484, texture_seed: 1240725193}
  passage: {shape: sphere, y: -1.1003, z: 1.8544, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.6202, texture_seed: 969297624}
  passage: {shape: sphere, y: -0.9497, z: 1.3947, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.2727, texture_seed: 113648112}
  passage: {shape: sphere, y: -0.5617, z: 1.2138, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8289, texture_seed: 1529071398}
  passage: {shape: sphere, y: 0.3081, z: 1.5927, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1983, texture_seed: 178577918}
  passage: {shape: sphere, y: -0.4136, z: 2.2765, size: 2.0}
  mesh: meshes/wall_04.obj
