format_version: 1
name: level_081
seed: 4000
corridor: {length: 31.5431, width: 6.0, height: 4.0, shade: 0.5317}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.5431
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6139, texture_seed: 1708383423}
  passage: {shape: sphere, y: 0.9872, z: 1.5945, size: 2.1331}
  mesh: meshes/wall_00.obj
- x: 8.2321
  thickness: 0.3
  appearance: {shade: 0.2498, texture_seed: 990293119}
  passage: {shape: sphere, y: 0.9172, z: 2.3062, size: 1.7936}
  mesh: meshes/wall_01.obj
- x: 12.3811
  thickness: 0.3
  appearance: {shade: 0.8717, texture_seed: 1856857641}
  passage: {shape: sphere, y: 0.7173, z: 2.0947, size: 1.7001}
  mesh: meshes/wall_02.obj
- x: 15.8867
  thickness: 0.3
  appearance: {shade: 0.2652, texture_seed: 400081111}
  passage: {shape: sphere, y: 0.1542, z: 2.6113, size: 2.0549}
  mesh: meshes/wall_03.obj
- x: 19.8072
  thickness: 0.3
  appearance: {shade: 0.6686, texture_seed: 1600978026}
  passage: {shape: sphere, y: -0.6814, z: 2.6305, size: 2.2831}
  mesh: meshes/wall_04.obj
- x: 24.2481
  thickness: 0.3
  appearance: {shade: 0.2063, texture_seed: 843898281}
  passage: {shape: sphere, y: -0.5041, z: 2.745, size: 1.8499}
  mesh: meshes/wall_05.obj
- x: 28.9931
  thickness: 0.3
  appearance: {shade: 0.7913, texture_seed: 381639541}
  passage: {shape: cube, y: 0.5615, z: 2.2845, size: 2.3879}
  mesh: meshes/wall_06.obj
