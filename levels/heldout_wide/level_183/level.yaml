format_version: 1
name: level_183
seed: 5000
corridor: {length: 35.0258, width: 6.0, height: 4.0, shade: 0.5213}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.0258
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8139, texture_seed: 1221431716}
  passage: {shape: cube, y: 0.0073, z: 2.4599, size: 1.4139}
  mesh: meshes/wall_00.obj
- x: 8.9602
  thickness: 0.3
  appearance: {shade: 0.2982, texture_seed: 2060649944}
  passage: {shape: sphere, y: -0.1807, z: 1.8412, size: 2.3302}
  mesh: meshes/wall_01.obj
- x: 12.5671
  thickness: 0.3
  appearance: {shade: 0.8341, texture_seed: 1527743483}
  passage: {shape: cube, y: -1.1839, z: 1.2335, size: 1.6036}
  mesh: meshes/wall_02.obj
- x: 17.9738
  thickness: 0.3
  appearance: {shade: 0.3149, texture_seed: 269286344}
  passage: {shape: cube, y: -0.2813, z: 2.6194, size: 2.215}
  mesh: meshes/wall_03.obj
- x: 22.9966
  thickness: 0.3
  appearance: {shade: 0.6296, texture_seed: 2008940790}
  passage: {shape: cube, y: -0.6689, z: 2.753, size: 1.5925}
  mesh: meshes/wall_04.obj
- x: 27.9722
  thickness: 0.3
  appearance: {shade: 0.1973, texture_seed: 490967716}
  passage: {shape: cube, y: 1.2616, z: 1.8854, size: 1.1837}
  mesh: meshes/wall_05.obj
- x: 32.4758
  thickness: 0.3
  appearance: {shade: 0.8713, texture_seed: 1224380410}
  passage: {shape: cube, y: 0.4378, z: 1.7839, size: 2.055}
  mesh: meshes/wall_06.obj
