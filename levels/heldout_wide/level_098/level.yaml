format_version: 1
name: level_098
seed: 5000
corridor: {length: 34.2222, width: 6.0, height: 4.0, shade: 0.5417}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.2222
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3078, texture_seed: 377447602}
  passage: {shape: sphere, y: -0.0699, z: 2.0721, size: 1.4522}
  mesh: meshes/wall_00.obj
- x: 7.0237
  thickness: 0.3
  appearance: {shade: 0.7615, texture_seed: 878302991}
  passage: {shape: cube, y: -0.6345, z: 2.065, size: 1.4208}
  mesh: meshes/wall_01.obj
- x: 10.9074
  thickness: 0.3
  appearance: {shade: 0.24, texture_seed: 1081089153}
  passage: {shape: cube, y: -0.2854, z: 2.2741, size: 1.8324}
  mesh: meshes/wall_02.obj
- x: 16.0562
  thickness: 0.3
  appearance: {shade: 0.6436, texture_seed: 872367645}
  passage: {shape: cube, y: 0.4031, z: 1.46, size: 2.0825}
  mesh: meshes/wall_03.obj
- x: 22.0084
  thickness: 0.3
  appearance: {shade: 0.264, texture_seed: 1923786339}
  passage: {shape: cube, y: 0.4226, z: 1.668, size: 1.5237}
  mesh: meshes/wall_04.obj
- x: 26.2735
  thickness: 0.3
  appearance: {shade: 0.8182, texture_seed: 487173139}
  passage: {shape: sphere, y: 0.4724, z: 1.6702, size: 1.4727}
  mesh: meshes/wall_05.obj
- x: 31.6722
  thickness: 0.3
  appearance: {shade: 0.1884, texture_seed: 200755270}
  passage: {shape: cube, y: -0.0281, z: 1.6301, size: 1.4747}
  mesh: meshes/wall_06.obj
