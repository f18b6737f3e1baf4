format_version: 1
name: level_022
seed: 5000
corridor: {length: 62.8427, width: 6.0, height: 4.0, shade: 0.4953}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 60.8427
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1902, texture_seed: 1655255964}
  passage: {shape: cube, y: -0.9545, z: 2.5648, size: 1.599}
  mesh: meshes/wall_00.obj
- x: 7.1181
  thickness: 0.3
  appearance: {shade: 0.7756, texture_seed: 1813896104}
  passage: {shape: sphere, y: -1.4935, z: 2.3833, size: 1.258}
  mesh: meshes/wall_01.obj
- x: 10.2811
  thickness: 0.3
  appearance: {shade: 0.1581, texture_seed: 950668800}
  passage: {shape: cube, y: 0.8283, z: 2.7409, size: 1.6962}
  mesh: meshes/wall_02.obj
- x: 14.3325
  thickness: 0.3
  appearance: {shade: 0.7748, texture_seed: 1874678388}
  passage: {shape: sphere, y: -0.5919, z: 2.1516, size: 1.2252}
  mesh: meshes/wall_03.obj
- x: 19.2088
  thickness: 0.3
  appearance: {shade: 0.3262, texture_seed: 1277928123}
  passage: {shape: sphere, y: 0.5149, z: 2.7922, size: 1.4284}
  mesh: meshes/wall_04.obj
- x: 24.4992
  thickness: 0.3
  appearance: {shade: 0.6238, texture_seed: 1182269066}
  passage: {shape: cube, y: -0.3382, z: 1.9111, size: 2.158}
  mesh: meshes/wall_05.obj
- x: 27.8641
  thickness: 0.3
  appearance: {shade: 0.3591, texture_seed: 1486202008}
  passage: {shape: cube, y: 0.3892, z: 1.2555, size: 1.173}
  mesh: meshes/wall_06.obj
- x: 31.5795
  thickness: 0.3
  appearance: {shade: 0.7128, texture_seed: 1477468664}
  passage: {shape: sphere, y: 0.0478, z: 1.9827, size: 1.3306}
  mesh: meshes/wall_07.obj
- x: 36.0534
  thickness: 0.3
  appearance: {shade: 0.3314, texture_seed: 1444562795}
  passage: {shape: sphere, y: 0.9033, z: 2.4278, size: 1.9784}
  mesh: meshes/wall_08.obj
- x: 39.4078
  thickness: 0.3
  appearance: {shade: 0.8674, texture_seed: 1636969508}
  passage: {shape: cube, y: -0.8589, z: 2.6526, size: 1.6447}
  mesh: meshes/wall_09.obj
- x: 45.0794
  thickness: 0.3
  appearance: {shade: 0.2037, texture_seed: 1029432926}
  passage: {shape: cube, y: 1.4641, z: 1.2888, size: 1.3786}
  mesh: meshes/wall_10.obj
- x: 49.7624
  thickness: 0.3
  appearance: {shade: 0.6394, texture_seed: 1958776474}
  passage: {shape: cube, y: -1.4155, z: 1.4504, size: 1.1109}
  mesh: meshes/wall_11.obj
- x: 54.7171
  thickness: 0.3
  appearance: {shade: 0.1853, texture_seed: 291560489}
  passage: {shape: cube, y: -1.1055, z: 2.4909, size: 1.5401}
  mesh: meshes/wall_12.obj
- x: 60.2927
  thickness: 0.3
  appearance: {shade: 0.6155, texture_seed: 1864328056}
  passage: {shape: cube, y: 1.2821, z: 1.8072, size: 1.5874}
  mesh: meshes/wall_13.obj
