format_version: 1
name: level_028
seed: 4000
corridor: {length: 24.7173, width: 6.0, height: 4.0, shade: 0.6047}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 22.7173
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8363, texture_seed: 320727952}
  passage: {shape: sphere, y: -0.5305, z: 1.7213, size: 1.9719}
  mesh: meshes/wall_00.obj
- x: 6.6841
  thickness: 0.3
  appearance: {shade: 0.1699, texture_seed: 183170506}
  passage: {shape: cube, y: 0.6066, z: 1.9255, size: 2.3501}
  mesh: meshes/wall_01.obj
- x: 11.5658
  thickness: 0.3
  appearance: {shade: 0.5919, texture_seed: 1285538626}
  passage: {shape: cube, y: -0.254, z: 1.2989, size: 1.7382}
  mesh: meshes/wall_02.obj
- x: 15.8227
  thickness: 0.3
  appearance: {shade: 0.1952, texture_seed: 1561591415}
  passage: {shape: cube, y: -1.3073, z: 1.2207, size: 1.6861}
  mesh: meshes/wall_03.obj
- x: 19.1315
  thickness: 0.3
  appearance: {shade: 0.596, texture_seed: 1070020147}
  passage: {shape: sphere, y: -0.1782, z: 1.4638, size: 2.1989}
  mesh: meshes/wall_04.obj
- x: 22.1673
  thickness: 0.3
  appearance: {shade: 0.1145, texture_seed: 1933962831}
  passage: {shape: sphere, y: -1.3004, z: 2.1647, size: 2.0323}
  mesh: meshes/wall_05.obj
