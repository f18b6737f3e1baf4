format_version: 1
name: level_048
seed: 5000
corridor: {length: 35.2563, width: 6.0, height: 4.0, shade: 0.4507}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.2563
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6002, texture_seed: 1592800014}
  passage: {shape: sphere, y: -0.7278, z: 1.7631, size: 2.3856}
  mesh: meshes/wall_00.obj
- x: 8.1553
  thickness: 0.3
  appearance: {shade: 0.1255, texture_seed: 1796897379}
  passage: {shape: sphere, y: -0.4919, z: 1.3961, size: 1.1546}
  mesh: meshes/wall_01.obj
- x: 12.8233
  thickness: 0.3
  appearance: {shade: 0.7011, texture_seed: 1016855873}
  passage: {shape: cube, y: 1.0884, z: 2.0668, size: 1.6643}
  mesh: meshes/wall_02.obj
- x: 17.5274
  thickness: 0.3
  appearance: {shade: 0.23, texture_seed: 789858291}
  passage: {shape: sphere, y: 1.3905, z: 1.6791, size: 1.9889}
  mesh: meshes/wall_03.obj
- x: 23.4935
  thickness: 0.3
  appearance: {shade: 0.6897, texture_seed: 1680495165}
  passage: {shape: sphere, y: 0.9958, z: 2.3712, size: 1.9443}
  mesh: meshes/wall_04.obj
- x: 29.3369
  thickness: 0.3
  appearance: {shade: 0.1732, texture_seed: 69271991}
  passage: {shape: cube, y: 1.3406, z: 2.6757, size: 1.1696}
  mesh: meshes/wall_05.obj
- x: 32.7063
  thickness: 0.3
  appearance: {shade: 0.8436, texture_seed: 574935644}
  passage: {shape: cube, y: 1.3741, z: 2.3038, size: 2.2987}
  mesh: meshes/wall_06.obj
