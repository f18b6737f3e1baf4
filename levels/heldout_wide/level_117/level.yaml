format_version: 1
name: level_117
seed: 5000
corridor: {length: 26.4902, width: 6.0, height: 4.0, shade: 0.6264}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.4902
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1632, texture_seed: 1752681856}
  passage: {shape: cube, y: 0.8286, z: 2.324, size: 2.3498}
  mesh: meshes/wall_00.obj
- x: 7.634
  thickness: 0.3
  appearance: {shade: 0.6715, texture_seed: 1084411412}
  passage: {shape: sphere, y: 0.9029, z: 2.4991, size: 1.7756}
  mesh: meshes/wall_01.obj
- x: 12.2938
  thickness: 0.3
  appearance: {shade: 0.342, texture_seed: 1148636076}
  passage: {shape: cube, y: -0.3301, z: 1.3928, size: 2.2594}
  mesh: meshes/wall_02.obj
- x: 16.4964
  thickness: 0.3
  appearance: {shade: 0.6254, texture_seed: 2089602961}
  passage: {shape: cube, y: -1.0877, z: 2.3532, size: 2.3408}
  mesh: meshes/wall_03.obj
- x: 20.2421
  thickness: 0.3
  appearance: {shade: 0.3558, texture_seed: 250392093}
  passage: {shape: cube, y: 1.4017, z: 1.5281, size: 1.3565}
  mesh: meshes/wall_04.obj
- x: 23.9402
  thickness: 0.3
  appearance: {shade: 0.766, texture_seed: 1986694638}
  passage: {shape: sphere, y: -0.5789, z: 1.8292, size: 1.193}
  mesh: meshes/wall_05.obj
