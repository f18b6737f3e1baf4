format_version: 1
name: level_005
seed: 4000
corridor: {length: 13.9537, width: 6.0, height: 4.0, shade: 0.6522}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 11.9537
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8709, texture_seed: 934260450}
  passage: {shape: sphere, y: 0.1929, z: 1.703, size: 1.7956}
  mesh: meshes/wall_00.obj
- x: 8.2333
  thickness: 0.3
  appearance: {shade: 0.2794, texture_seed: 1393852907}
  passage: {shape: sphere, y: 1.0584, z: 1.3581, size: 1.8563}
  mesh: meshes/wall_01.obj
- x: 11.4037
  thickness: 0.3
  appearance: {shade: 0.7985, texture_seed: 1643930979}
  passage: {shape: sphere, y: 1.2445, z: 1.2856, size: 1.7142}
  mesh: meshes/wall_02.obj
