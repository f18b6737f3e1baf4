format_version: 1
name: level_053
seed: 4000
corridor: {length: 25.006, width: 6.0, height: 4.0, shade: 0.5801}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 23.006
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.855, texture_seed: 1362956824}
  passage: {shape: sphere, y: 1.1242, z: 2.6746, size: 1.6549}
  mesh: meshes/wall_00.obj
- x: 8.1875
  thickness: 0.3
  appearance: {shade: 0.1108, texture_seed: 1681440061}
  passage: {shape: cube, y: 1.1025, z: 2.256, size: 2.0749}
  mesh: meshes/wall_01.obj
- x: 11.5872
  thickness: 0.3
  appearance: {shade: 0.5856, texture_seed: 1564186348}
  passage: {shape: cube, y: 0.1573, z: 2.6972, size: 1.7596}
  mesh: meshes/wall_02.obj
- x: 16.2628
  thickness: 0.3
  appearance: {shade: 0.1445, texture_seed: 1388062572}
  passage: {shape: cube, y: -0.4698, z: 2.0297, size: 2.1438}
  mesh: meshes/wall_03.obj
- x: 19.3971
  thickness: 0.3
  appearance: {shade: 0.8981, texture_seed: 756129998}
  passage: {shape: sphere, y: -0.2298, z: 1.6699, size: 1.9819}
  mesh: meshes/wall_04.obj
- x: 22.456
  thickness: 0.3
  appearance: {shade: 0.2105, texture_seed: 1055584921}
  passage: {shape: sphere, y: -0.2352, z: 1.9047, size: 2.3644}
  mesh: meshes/wall_05.obj
