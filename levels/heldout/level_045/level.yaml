format_version: 1
name: level_045
seed: 4000
corridor: {length: 33.6108, width: 6.0, height: 4.0, shade: 0.4841}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.6108
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.115, texture_seed: 258739805}
  passage: {shape: sphere, y: 0.2569, z: 2.7043, size: 1.9514}
  mesh: meshes/wall_00.obj
- x: 7.5893
  thickness: 0.3
  appearance: {shade: 0.5827, texture_seed: 1370037410}
  passage: {shape: sphere, y: -0.4286, z: 2.1775, size: 2.3466}
  mesh: meshes/wall_01.obj
- x: 12.2751
  thickness: 0.3
  appearance: {shade: 0.2542, texture_seed: 44958907}
  passage: {shape: sphere, y: -0.8241, z: 2.201, size: 1.6476}
  mesh: meshes/wall_02.obj
- x: 16.077
  thickness: 0.3
  appearance: {shade: 0.7741, texture_seed: 1666562807}
  passage: {shape: sphere, y: -1.1704, z: 1.7797, size: 2.0569}
  mesh: meshes/wall_03.obj
- x: 20.1385
  thickness: 0.3
  appearance: {shade: 0.3479, texture_seed: 879985768}
  passage: {shape: cube, y: -1.4155, z: 1.3687, size: 1.8483}
  mesh: meshes/wall_04.obj
- x: 23.4949
  thickness: 0.3
  appearance: {shade: 0.5921, texture_seed: 92086714}
  passage: {shape: cube, y: -0.4668, z: 1.4611, size: 2.0444}
  mesh: meshes/wall_05.obj
- x: 26.9389
  thickness: 0.3
  appearance: {shade: 0.2311, texture_seed: 945684387}
  passage: {shape: sphere, y: 0.4335, z: 1.4953, size: 1.6793}
  mesh: meshes/wall_06.obj
- x: 31.0608
  thickness: 0.3
  appearance: {shade: 0.6397, texture_seed: 1981392760}
  passage: {shape: sphere, y: 0.6474, z: 1.6534, size: 2.0619}
  mesh: meshes/wall_07.obj
