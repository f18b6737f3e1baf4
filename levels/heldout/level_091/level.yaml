format_version: 1
name: level_091
seed: 4000
corridor: {length: 36.1049, width: 6.0, height: 4.0, shade: 0.6352}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 34.1049
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.084, texture_seed: 1644861446}
  passage: {shape: cube, y: 1.0571, z: 2.1841, size: 2.1032}
  mesh: meshes/wall_00.obj
- x: 8.5344
  thickness: 0.3
  appearance: {shade: 0.8074, texture_seed: 633556083}
  passage: {shape: cube, y: 0.756, z: 1.7556, size: 1.982}
  mesh: meshes/wall_01.obj
- x: 13.0685
  thickness: 0.3
  appearance: {shade: 0.089, texture_seed: 1940641972}
  passage: {shape: sphere, y: -0.1202, z: 1.4097, size: 1.89}
  mesh: meshes/wall_02.obj
- x: 17.3683
  thickness: 0.3
  appearance: {shade: 0.7206, texture_seed: 305429986}
  passage: {shape: sphere, y: 0.2059, z: 1.7507, size: 1.7483}
  mesh: meshes/wall_03.obj
- x: 21.4074
  thickness: 0.3
  appearance: {shade: 0.1718, texture_seed: 167272144}
  passage: {shape: sphere, y: 0.6479, z: 1.5009, size: 1.6462}
  mesh: meshes/wall_04.obj
- x: 26.3687
  thickness: 0.3
  appearance: {shade: 0.6584, texture_seed: 954595516}
  passage: {shape: sphere, y: 0.2941, z: 1.7236, size: 2.3684}
  mesh: meshes/wall_05.obj
- x: 30.2954
  thickness: 0.3
  appearance: {shade: 0.3012, texture_seed: 483974196}
  passage: {shape: sphere, y: -0.4434, z: 2.3229, size: 2.2954}
  mesh: meshes/wall_06.obj
- x: 33.5549
  thickness: 0.3
  appearance: {shade: 0.8199, texture_seed: 1089472820}
  passage: {shape: cube, y: 0.7391, z: 1.5897, size: 2.2535}
  mesh: meshes/wall_07.obj
