format_version: 1
name: level_066
seed: 4000
corridor: {length: 22.1898, width: 6.0, height: 4.0, shade: 0.4873}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.1898
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7904, texture_seed: 859446203}
  passage: {shape: cube, y: 0.5062, z: 2.5584, size: 2.042}
  mesh: meshes/wall_00.obj
- x: 7.6147
  thickness: 0.3
  appearance: {shade: 0.325, texture_seed: 298725135}
  passage: {shape: sphere, y: -0.6265, z: 2.6759, size: 1.6978}
  mesh: meshes/wall_01.obj
- x: 11.4584
  thickness: 0.3
  appearance: {shade: 0.7862, texture_seed: 1530416065}
  passage: {shape: cube, y: -0.9261, z: 2.4683, size: 2.0552}
  mesh: meshes/wall_02.obj
- x: 14.8565
  thickness: 0.3
  appearance: {shade: 0.1726, texture_seed: 219316329}
  passage: {shape: cube, y: -0.1459, z: 2.2093, size: 2.0125}
  mesh: meshes/wall_03.obj
- x: 19.6398
  thickness: 0.3
  appearance: {shade: 0.7188, texture_seed: 1428115897}
  passage: {shape: cube, y: 0.9139, z: 2.5592, size: 1.681}
  mesh: meshes/wall_04.obj
