format_version: 1
name: level_141
seed: 5000
corridor: {length: 49.4892, width: 6.0, height: 4.0, shade: 0.495}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 47.4892
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2945, texture_seed: 106926303}
  passage: {shape: cube, y: -1.01, z: 2.4694, size: 2.1015}
  mesh: meshes/wall_00.obj
- x: 9.5798
  thickness: 0.3
  appearance: {shade: 0.7291, texture_seed: 1167958548}
  passage: {shape: cube, y: -1.0258, z: 2.0177, size: 1.6423}
  mesh: meshes/wall_01.obj
- x: 15.4116
  thickness: 0.3
  appearance: {shade: 0.2056, texture_seed: 18729139}
  passage: {shape: cube, y: 0.0522, z: 2.7108, size: 1.7871}
  mesh: meshes/wall_02.obj
- x: 21.0542
  thickness: 0.3
  appearance: {shade: 0.6845, texture_seed: 720104443}
  passage: {shape: cube, y: 0.94, z: 1.9127, size: 1.2761}
  mesh: meshes/wall_03.obj
- x: 25.5817
  thickness: 0.3
  appearance: {shade: 0.2456, texture_seed: 1265658952}
  passage: {shape: cube, y: 0.657, z: 1.7687, size: 1.853}
  mesh: meshes/wall_04.obj
- x: 30.4579
  thickness: 0.3
  appearance: {shade: 0.8051, texture_seed: 369536640}
  passage: {shape: cube, y: -0.0135, z: 1.3959, size: 2.1062}
  mesh: meshes/wall_05.obj
- x: 35.7567
  thickness: 0.3
  appearance: {shade: 0.3294, texture_seed: 1333732872}
  passage: {shape: sphere, y: -0.6799, z: 2.5176, size: 1.3915}
  mesh: meshes/wall_06.obj
- x: 41.0284
  thickness: 0.3
  appearance: {shade: 0.6632, texture_seed: 1879007937}
  passage: {shape: cube, y: 0.8278, z: 2.219, size: 1.9615}
  mesh: meshes/wall_07.obj
- x: 46.9392
  thickness: 0.3
  appearance: {shade: 0.1341, texture_seed: 1948714332}
  passage: {shape: cube, y: 1.3921, z: 2.1391, size: 2.2983}
  mesh: meshes/wall_08.obj
