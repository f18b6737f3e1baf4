format_version: 1
name: level_074
seed: 5000
corridor: {length: 42.8993, width: 6.0, height: 4.0, shade: 0.6189}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 40.8993
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.251, texture_seed: 576170561}
  passage: {shape: cube, y: 0.0842, z: 2.0258, size: 1.7511}
  mesh: meshes/wall_00.obj
- x: 9.2114
  thickness: 0.3
  appearance: {shade: 0.7234, texture_seed: 521133109}
  passage: {shape: sphere, y: -1.2454, z: 1.6366, size: 1.9715}
  mesh: meshes/wall_01.obj
- x: 13.8685
  thickness: 0.3
  appearance: {shade: 0.1292, texture_seed: 151458502}
  passage: {shape: cube, y: -1.2642, z: 2.1964, size: 1.8225}
  mesh: meshes/wall_02.obj
- x: 18.3778
  thickness: 0.3
  appearance: {shade: 0.7509, texture_seed: 182483820}
  passage: {shape: sphere, y: 1.3039, z: 1.6223, size: 1.6057}
  mesh: meshes/wall_03.obj
- x: 21.4748
  thickness: 0.3
  appearance: {shade: 0.3011, texture_seed: 183202536}
  passage: {shape: sphere, y: 0.659, z: 2.2802, size: 1.4804}
  mesh: meshes/wall_04.obj
- x: 24.9338
  thickness: 0.3
  appearance: {shade: 0.7276, texture_seed: 847445969}
  passage: {shape: cube, y: 0.1877, z: 1.542, size: 1.3745}
  mesh: meshes/wall_05.obj
- x: 30.7568
  thickness: 0.3
  appearance: {shade: 0.1978, texture_seed: 884194452}
  passage: {shape: cube, y: -0.2249, z: 2.5601, size: 1.1984}
  mesh: meshes/wall_06.obj
- x: 36.3927
  thickness: 0.3
  appearance: {shade: 0.7909, texture_seed: 1210166288}
  passage: {shape: sphere, y: 1.4491, z: 2.6887, size: 2.2178}
  mesh: meshes/wall_07.obj
- x: 40.3493
  thickness: 0.3
  appearance: {shade: 0.3417, texture_seed: 1840320553}
  passage: {shape: cube, y: 0.203, z: 2.2048, size: 2.0167}
  mesh: meshes/wall_08.obj
