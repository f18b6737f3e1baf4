format_version: 1
name: level_015
seed: 5000
corridor: {length: 31.2755, width: 6.0, height: 4.0, shade: 0.605}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.2755
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6648, texture_seed: 1813652367}
  passage: {shape: cube, y: 0.4587, z: 2.152, size: 1.1107}
  mesh: meshes/wall_00.obj
- x: 7.9584
  thickness: 0.3
  appearance: {shade: 0.1896, texture_seed: 2012677563}
  passage: {shape: cube, y: -1.0371, z: 1.5986, size: 2.2116}
  mesh: meshes/wall_01.obj
- x: 13.2963
  thickness: 0.3
  appearance: {shade: 0.6651, texture_seed: 1552054162}
  passage: {shape: cube, y: 0.3575, z: 2.7521, size: 1.4939}
  mesh: meshes/wall_02.obj
- x: 16.9779
  thickness: 0.3
  appearance: {shade: 0.1365, texture_seed: 937358518}
  passage: {shape: sphere, y: 0.5989, z: 2.0976, size: 2.2702}
  mesh: meshes/wall_03.obj
- x: 22.7685
  thickness: 0.3
  appearance: {shade: 0.5853, texture_seed: 748406637}
  passage: {shape: sphere, y: 1.0711, z: 2.3096, size: 2.0799}
  mesh: meshes/wall_04.obj
- x: 28.7255
  thickness: 0.3
  appearance: {shade: 0.2511, texture_seed: 1222735849}
  passage: {shape: sphere, y: -0.0939, z: 2.7358, size: 1.7509}
  mesh: meshes/wall_05.obj
