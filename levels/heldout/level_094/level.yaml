format_version: 1
name: level_094
seed: 4000
corridor: {length: 17.5688, width: 6.0, height: 4.0, shade: 0.6744}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.5688
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6127, texture_seed: 1311904720}
  passage: {shape: sphere, y: -0.3487, z: 1.292, size: 1.6889}
  mesh: meshes/wall_00.obj
- x: 8.0118
  thickness: 0.3
  appearance: {shade: 0.153, texture_seed: 894762270}
  passage: {shape: cube, y: -1.3899, z: 2.0193, size: 2.129}
  mesh: meshes/wall_01.obj
- x: 11.92
  thickness: 0.3
  appearance: {shade: 0.819, texture_seed: 794229417}
  passage: {shape: sphere, y: -0.9518, z: 2.0837, size: 2.3924}
  mesh: meshes/wall_02.obj
- x: 15.0188
  thickness: 0.3
  appearance: {shade: 0.2564, texture_seed: 1068082696}
  passage: {shape: cube, y: -0.6446, z: 2.2392, size: 2.0778}
  mesh: meshes/wall_03.obj
