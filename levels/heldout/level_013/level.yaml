format_version: 1
name: level_013
seed: 4000
corridor: {length: 31.0521, width: 6.0, height: 4.0, shade: 0.6232}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.0521
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8625, texture_seed: 1328704483}
  passage: {shape: sphere, y: 0.0332, z: 1.41, size: 2.0966}
  mesh: meshes/wall_00.obj
- x: 6.9294
  thickness: 0.3
  appearance: {shade: 0.3217, texture_seed: 1274404776}
  passage: {shape: sphere, y: 0.5248, z: 1.9446, size: 1.7511}
  mesh: meshes/wall_01.obj
- x: 11.2455
  thickness: 0.3
  appearance: {shade: 0.6683, texture_seed: 1283893724}
  passage: {shape: cube, y: 0.3789, z: 2.3075, size: 2.0854}
  mesh: meshes/wall_02.obj
- x: 14.5378
  thickness: 0.3
  appearance: {shade: 0.288, texture_seed: 423621489}
  passage: {shape: cube, y: 0.8651, z: 2.2094, size: 2.0607}
  mesh: meshes/wall_03.obj
- x: 19.3405
  thickness: 0.3
  appearance: {shade: 0.7535, texture_seed: 1506598864}
  passage: {shape: cube, y: 0.4827, z: 1.4451, size: 1.638}
  mesh: meshes/wall_04.obj
- x: 23.9045
  thickness: 0.3
  appearance: {shade: 0.2036, texture_seed: 1924941807}
  passage: {shape: cube, y: 0.191, z: 1.4746, size: 2.2368}
  mesh: meshes/wall_05.obj
- x: 28.5021
  thickness: 0.3
  appearance: {shade: 0.7116, texture_seed: 1683047883}
  passage: {shape: sphere, y: 1.2171, z: 2.0674, size: 1.7674}
  mesh: meshes/wall_06.obj
