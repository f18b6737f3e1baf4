format_version: 1
name: level_164
seed: 5000
corridor: {length: 19.7535, width: 6.0, height: 4.0, shade: 0.6967}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 17.7535
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7425, texture_seed: 203969022}
  passage: {shape: sphere, y: -0.7801, z: 2.712, size: 1.7148}
  mesh: meshes/wall_00.obj
- x: 8.9772
  thickness: 0.3
  appearance: {shade: 0.1662, texture_seed: 2130089644}
  passage: {shape: cube, y: -1.336, z: 1.9576, size: 2.1034}
  mesh: meshes/wall_01.obj
- x: 13.3503
  thickness: 0.3
  appearance: {shade: 0.7422, texture_seed: 1179865279}
  passage: {shape: cube, y: 0.6054, z: 2.4813, size: 2.3597}
  mesh: meshes/wall_02.obj
- x: 17.2035
  thickness: 0.3
  appearance: {shade: 0.1693, texture_seed: 1490086224}
  passage: {shape: cube, y: -1.2494, z: 2.1718, size: 1.5523}
  mesh: meshes/wall_03.obj
