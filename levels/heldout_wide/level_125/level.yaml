format_version: 1
name: level_125
seed: 5000
corridor: {length: 29.4953, width: 6.0, height: 4.0, shade: 0.6819}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 27.4953
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.643, texture_seed: 595929229}
  passage: {shape: cube, y: -1.3837, z: 2.7079, size: 1.2221}
  mesh: meshes/wall_00.obj
- x: 7.2671
  thickness: 0.3
  appearance: {shade: 0.1482, texture_seed: 1576335664}
  passage: {shape: cube, y: 0.416, z: 2.6121, size: 1.2725}
  mesh: meshes/wall_01.obj
- x: 10.5007
  thickness: 0.3
  appearance: {shade: 0.8254, texture_seed: 1927932939}
  passage: {shape: cube, y: 1.0049, z: 1.5644, size: 1.7344}
  mesh: meshes/wall_02.obj
- x: 16.483
  thickness: 0.3
  appearance: {shade: 0.1839, texture_seed: 678421717}
  passage: {shape: cube, y: -0.8479, z: 2.4584, size: 2.2478}
  mesh: meshes/wall_03.obj
- x: 22.038
  thickness: 0.3
  appearance: {shade: 0.807, texture_seed: 1699140557}
  passage: {shape: cube, y: 0.1372, z: 1.2005, size: 1.9524}
  mesh: meshes/wall_04.obj
- x: 26.9453
  thickness: 0.3
  appearance: {shade: 0.309, texture_seed: 848091348}
  passage: {shape: cube, y: -1.3169, z: 1.2922, size: 2.1567}
  mesh: meshes/wall_05.obj
