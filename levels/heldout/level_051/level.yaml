format_version: 1
name: level_051
seed: 4000
corridor: {length: 18.2448, width: 6.0, height: 4.0, shade: 0.4128}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.2448
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3201, texture_seed: 1273761299}
  passage: {shape: cube, y: -0.8791, z: 2.017, size: 2.22}
  mesh: meshes/wall_00.obj
- x: 8.2779
  thickness: 0.3
  appearance: {shade: 0.7159, texture_seed: 101356969}
  passage: {shape: cube, y: -0.1004, z: 1.7823, size: 1.6481}
  mesh: meshes/wall_01.obj
- x: 12.6029
  thickness: 0.3
  appearance: {shade: 0.0994, texture_seed: 445714596}
  passage: {shape: cube, y: 0.4033, z: 1.2627, size: 1.6594}
  mesh: meshes/wall_02.obj
- x: 15.6948
  thickness: 0.3
  appearance: {shade: 0.5828, texture_seed: 1503338373}
  passage: {shape: cube, y: -0.2983, z: 1.6999, size: 1.9834}
  mesh: meshes/wall_03.obj
