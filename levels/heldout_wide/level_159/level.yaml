format_version: 1
name: level_159
seed: 5000
corridor: {length: 20.746, width: 6.0, height: 4.0, shade: 0.6839}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 18.746
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6741, texture_seed: 1828844097}
  passage: {shape: cube, y: -0.5255, z: 1.839, size: 1.5182}
  mesh: meshes/wall_00.obj
- x: 7.2487
  thickness: 0.3
  appearance: {shade: 0.2748, texture_seed: 257837795}
  passage: {shape: sphere, y: -0.0193, z: 1.6767, size: 2.0261}
  mesh: meshes/wall_01.obj
- x: 12.9612
  thickness: 0.3
  appearance: {shade: 0.8675, texture_seed: 1534259199}
  passage: {shape: cube, y: 0.6977, z: 2.2582, size: 2.1621}
  mesh: meshes/wall_02.obj
- x: 18.196
  thickness: 0.3
  appearance: {shade: 0.3003, texture_seed: 407175255}
  passage: {shape: sphere, y: -0.3161, z: 1.7293, size: 1.4252}
  mesh: meshes/wall_03.obj
