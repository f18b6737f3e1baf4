format_version: 1
name: level_003
seed: 4000
corridor: {length: 27.5404, width: 6.0, height: 4.0, shade: 0.699}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 25.5404
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8207, texture_seed: 1814352384}
  passage: {shape: sphere, y: 0.4947, z: 2.4108, size: 2.0482}
  mesh: meshes/wall_00.obj
- x: 8.1688
  thickness: 0.3
  appearance: {shade: 0.2439, texture_seed: 1237677402}
  passage: {shape: sphere, y: 0.7082, z: 2.5142, size: 2.3421}
  mesh: meshes/wall_01.obj
- x: 13.0623
  thickness: 0.3
  appearance: {shade: 0.7388, texture_seed: 1212869966}
  passage: {shape: sphere, y: -0.0432, z: 2.7327, size: 1.7904}
  mesh: meshes/wall_02.obj
- x: 17.2529
  thickness: 0.3
  appearance: {shade: 0.0989, texture_seed: 953742948}
  passage: {shape: cube, y: -0.9501, z: 2.0851, size: 2.2361}
  mesh: meshes/wall_03.obj
- x: 21.5627
  thickness: 0.3
  appearance: {shade: 0.7503, texture_seed: 237844113}
  passage: {shape: sphere, y: 0.1215, z: 1.8754, size: 2.2233}
  mesh: meshes/wall_04.obj
- x: 24.9904
  thickness: 0.3
  appearance: {shade: 0.2067, texture_seed: 26916761}
  passage: {shape: sphere, y: 0.0234, z: 2.4784, size: 2.0484}
  mesh: meshes/wall_05.obj
