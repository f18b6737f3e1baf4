format_version: 1
name: level_109
seed: 5000
corridor: {length: 64.1236, width: 6.0, height: 4.0, shade: 0.492}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 62.1236
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2087, texture_seed: 1640757850}
  passage: {shape: cube, y: -0.5368, z: 2.5722, size: 1.3586}
  mesh: meshes/wall_00.obj
- x: 6.8589
  thickness: 0.3
  appearance: {shade: 0.8839, texture_seed: 2048795352}
  passage: {shape: sphere, y: 0.8342, z: 2.6057, size: 1.3956}
  mesh: meshes/wall_01.obj
- x: 10.9067
  thickness: 0.3
  appearance: {shade: 0.1892, texture_seed: 1061952687}
  passage: {shape: sphere, y: -0.994, z: 1.4015, size: 1.4602}
  mesh: meshes/wall_02.obj
- x: 14.893
  thickness: 0.3
  appearance: {shade: 0.6939, texture_seed: 1863644037}
  passage: {shape: cube, y: -0.601, z: 1.4401, size: 2.1232}
  mesh: meshes/wall_03.obj
- x: 20.5789
  thickness: 0.3
  appearance: {shade: 0.2285, texture_seed: 1141357098}
  passage: {shape: cube, y: -1.2011, z: 2.5963, size: 1.1512}
  mesh: meshes/wall_04.obj
- x: 23.6866
  thickness: 0.3
  appearance: {shade: 0.8134, texture_seed: 351063919}
  passage: {shape: sphere, y: 1.4318, z: 2.5961, size: 1.3762}
  mesh: meshes/wall_05.obj
- x: 29.6749
  thickness: 0.3
  appearance: {shade: 0.1509, texture_seed: 975337981}
  passage: {shape: sphere, y: -0.5426, z: 1.9548, size: 1.4839}
  mesh: meshes/wall_06.obj
- x: 33.5106
  thickness: 0.3
  appearance: {shade: 0.6348, texture_seed: 1556135806}
  passage: {shape: sphere, y: 0.9668, z: 1.9123, size: 1.614}
  mesh: meshes/wall_07.obj
- x: 37.7292
  thickness: 0.3
  appearance: {shade: 0.3338, texture_seed: 1061897189}
  passage: {shape: cube, y: -0.1481, z: 1.7283, size: 1.3161}
  mesh: meshes/wall_08.obj
- x: 42.1477
  thickness: 0.3
  appearance: {shade: 0.6824, texture_seed: 1534980559}
  passage: {shape: cube, y: 0.3903, z: 2.7671, size: 1.2858}
  mesh: meshes/wall_09.obj
- x: 47.7449
  thickness: 0.3
  appearance: {shade: 0.1634, texture_seed: 1961792437}
  passage: {shape: cube, y: 0.5689, z: 2.7341, size: 2.0792}
  mesh: meshes/wall_10.obj
- x: 52.9579
  thickness: 0.3
  appearance: {shade: 0.8258, texture_seed: 283412215}
  passage: {shape: cube, y: -1.2252, z: 1.9513, size: 1.8919}
  mesh: meshes/wall_11.obj
- x: 57.6116
  thickness: 0.3
  appearance: {shade: 0.3491, texture_seed: 1974749528}
  passage: {shape: cube, y: -1.2882, z: 2.3334, size: 1.7386}
  mesh: meshes/wall_12.obj
- x: 61.5736
  thickness: 0.3
  appearance: {shade: 0.8574, texture_seed: 6149655}
  passage: {shape: sphere, y: -0.9049, z: 2.457, size: 1.6937}
  mesh: meshes/wall_13.obj
