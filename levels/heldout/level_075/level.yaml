format_version: 1
name: level_075
seed: 4000
corridor: {length: 27.6792, width: 6.0, height: 4.0, shade: 0.5219}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 25.6792
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6179, texture_seed: 2057832814}
  passage: {shape: cube, y: 0.6376, z: 2.4022, size: 2.0299}
  mesh: meshes/wall_00.obj
- x: 7.1242
  thickness: 0.3
  appearance: {shade: 0.1424, texture_seed: 581306963}
  passage: {shape: cube, y: -0.2352, z: 2.2818, size: 1.7772}
  mesh: meshes/wall_01.obj
- x: 11.5986
  thickness: 0.3
  appearance: {shade: 0.8315, texture_seed: 1075563353}
  passage: {shape: cube, y: 0.442, z: 2.002, size: 2.3404}
  mesh: meshes/wall_02.obj
- x: 16.4408
  thickness: 0.3
  appearance: {shade: 0.1063, texture_seed: 1765217476}
  passage: {shape: sphere, y: 1.0805, z: 1.2364, size: 1.8645}
  mesh: meshes/wall_03.obj
- x: 20.7525
  thickness: 0.3
  appearance: {shade: 0.6048, texture_seed: 1838576445}
  passage: {shape: cube, y: 0.6981, z: 1.7093, size: 1.8045}
  mesh: meshes/wall_04.obj
- x: 25.1292
  thickness: 0.3
  appearance: {shade: 0.2848, texture_seed: 1886900934}
  passage: {shape: sphere, y: 0.221, z: 1.457, size: 2.154}
  mesh: meshes/wall_05.obj
