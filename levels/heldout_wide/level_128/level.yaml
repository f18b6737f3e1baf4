format_version: 1
name: level_128
seed: 5000
corridor: {length: 24.5625, width: 6.0, height: 4.0, shade: 0.5805}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 22.5625
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6641, texture_seed: 530704945}
  passage: {shape: sphere, y: -0.8404, z: 1.2768, size: 1.721}
  mesh: meshes/wall_00.obj
- x: 9.2392
  thickness: 0.3
  appearance: {shade: 0.2719, texture_seed: 754404891}
  passage: {shape: cube, y: 0.8642, z: 2.2727, size: 1.6657}
  mesh: meshes/wall_01.obj
- x: 13.323
  thickness: 0.3
  appearance: {shade: 0.8672, texture_seed: 2074549023}
  passage: {shape: cube, y: 1.1551, z: 1.4224, size: 1.6244}
  mesh: meshes/wall_02.obj
- x: 17.7643
  thickness: 0.3
  appearance: {shade: 0.2448, texture_seed: 2038505865}
  passage: {shape: cube, y: 0.5136, z: 2.4777, size: 2.2473}
  mesh: meshes/wall_03.obj
- x: 22.0125
  thickness: 0.3
  appearance: {shade: 0.7244, texture_seed: 852497392}
  passage: {shape: sphere, y: 0.1306, z: 2.2376, size: 1.8368}
  mesh: meshes/wall_04.obj
