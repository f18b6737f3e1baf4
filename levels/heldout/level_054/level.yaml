format_version: 1
name: level_054
seed: 4000
corridor: {length: 29.3157, width: 6.0, height: 4.0, shade: 0.5945}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.3157
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5955, texture_seed: 1909219481}
  passage: {shape: sphere, y: 1.4203, z: 1.4517, size: 1.7778}
  mesh: meshes/wall_00.obj
- x: 7.7013
  thickness: 0.3
  appearance: {shade: 0.2188, texture_seed: 485036758}
  passage: {shape: sphere, y: 0.2605, z: 2.028, size: 2.31}
  mesh: meshes/wall_01.obj
- x: 11.0738
  thickness: 0.3
  appearance: {shade: 0.8221, texture_seed: 771430524}
  passage: {shape: cube, y: -0.0544, z: 2.6769, size: 1.7863}
  mesh: meshes/wall_02.obj
- x: 15.032
  thickness: 0.3
  appearance: {shade: 0.2521, texture_seed: 1183523279}
  passage: {shape: sphere, y: 0.254, z: 2.3152, size: 1.913}
  mesh: meshes/wall_03.obj
- x: 18.5699
  thickness: 0.3
  appearance: {shade: 0.8672, texture_seed: 2046474626}
  passage: {shape: sphere, y: -0.2616, z: 2.502, size: 1.9662}
  mesh: meshes/wall_04.obj
- x: 22.5534
  thickness: 0.3
  appearance: {shade: 0.1458, texture_seed: 685506830}
  passage: {shape: sphere, y: 0.5309, z: 2.4697, size: 2.3422}
  mesh: meshes/wall_05.obj
- x: 26.7657
  thickness: 0.3
  appearance: {shade: 0.7682, texture_seed: 1098582513}
  passage: {shape: sphere, y: -0.3424, z: 2.36, size: 1.8842}
  mesh: meshes/wall_06.obj
