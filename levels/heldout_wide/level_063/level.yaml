format_version: 1
name: level_063
seed: 5000
corridor: {length: 26.6112, width: 6.0, height: 4.0, shade: 0.4127}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.6112
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1644, texture_seed: 1580725417}
  passage: {shape: sphere, y: -0.9027, z: 1.6435, size: 2.0368}
  mesh: meshes/wall_00.obj
- x: 8.8537
  thickness: 0.3
  appearance: {shade: 0.8532, texture_seed: 1960975845}
  passage: {shape: sphere, y: 0.2755, z: 2.4893, size: 1.8718}
  mesh: meshes/wall_01.obj
- x: 12.478
  thickness: 0.3
  appearance: {shade: 0.2392, texture_seed: 675512108}
  passage: {shape: cube, y: 1.398, z: 2.142, size: 1.8258}
  mesh: meshes/wall_02.obj
- x: 15.5893
  thickness: 0.3
  appearance: {shade: 0.7105, texture_seed: 827395308}
  passage: {shape: sphere, y: -0.4972, z: 1.5908, size: 1.8329}
  mesh: meshes/wall_03.obj
- x: 20.8446
  thickness: 0.3
  appearance: {shade: 0.3279, texture_seed: 1087609390}
  passage: {shape: cube, y: 0.5461, z: 2.22, size: 1.9754}
  mesh: meshes/wall_04.obj
- x: 24.0612
  thickness: 0.3
  appearance: {shade: 0.8642, texture_seed: 1105217884}
  passage: {shape: sphere, y: 0.9888, z: 2.0931, size: 1.1526}
  mesh: meshes/wall_05.obj
