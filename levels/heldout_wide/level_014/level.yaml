format_version: 1
name: level_014
seed: 5000
corridor: {length: 44.7152, width: 6.0, height: 4.0, shade: 0.6059}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 42.7152
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1202, texture_seed: 1417106820}
  passage: {shape: sphere, y: -0.5438, z: 2.7149, size: 2.0269}
  mesh: meshes/wall_00.obj
- x: 7.056
  thickness: 0.3
  appearance: {shade: 0.5897, texture_seed: 1858102378}
  passage: {shape: cube, y: 1.2014, z: 2.4808, size: 2.2962}
  mesh: meshes/wall_01.obj
- x: 11.5217
  thickness: 0.3
  appearance: {shade: 0.1887, texture_seed: 1291361597}
  passage: {shape: sphere, y: -0.2411, z: 1.4, size: 2.1955}
  mesh: meshes/wall_02.obj
- x: 15.4976
  thickness: 0.3
  appearance: {shade: 0.8529, texture_seed: 1577530743}
  passage: {shape: sphere, y: -0.8717, z: 2.2513, size: 1.3685}
  mesh: meshes/wall_03.obj
- x: 18.9708
  thickness: 0.3
  appearance: {shade: 0.2223, texture_seed: 1729831496}
  passage: {shape: cube, y: -0.6292, z: 1.4688, size: 1.9887}
  mesh: meshes/wall_04.obj
- x: 22.9077
  thickness: 0.3
  appearance: {shade: 0.7656, texture_seed: 2014471720}
  passage: {shape: cube, y: -0.9287, z: 2.5219, size: 1.8217}
  mesh: meshes/wall_05.obj
- x: 27.5211
  thickness: 0.3
  appearance: {shade: 0.1435, texture_seed: 1352062443}
  passage: {shape: sphere, y: -1.4077, z: 2.7131, size: 1.715}
  mesh: meshes/wall_06.obj
- x: 30.7934
  thickness: 0.3
  appearance: {shade: 0.7852, texture_seed: 544113926}
  passage: {shape: sphere, y: 0.2408, z: 1.5868, size: 1.0671}
  mesh: meshes/wall_07.obj
- x: 36.7034
  thickness: 0.3
  appearance: {shade: 0.3541, texture_seed: 66938540}
  passage: {shape: cube, y: 0.6552, z: 1.2003, size: 1.4318}
  mesh: meshes/wall_08.obj
- x: 42.1652
  thickness: 0.3
  appearance: {shade: 0.6197, texture_seed: 2020943946}
  passage: {shape: sphere, y: -0.5942, z: 1.7093, size: 1.1168}
  mesh: meshes/wall_09.obj
