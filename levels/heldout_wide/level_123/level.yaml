format_version: 1
name: level_123
seed: 5000
corridor: {length: 44.5981, width: 6.0, height: 4.0, shade: 0.6881}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 42.5981
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8511, texture_seed: 1732848821}
  passage: {shape: cube, y: 0.3676, z: 2.0373, size: 1.4132}
  mesh: meshes/wall_00.obj
- x: 9.5831
  thickness: 0.3
  appearance: {shade: 0.0887, texture_seed: 2036857643}
  passage: {shape: sphere, y: 1.1447, z: 2.1515, size: 2.2405}
  mesh: meshes/wall_01.obj
- x: 14.8876
  thickness: 0.3
  appearance: {shade: 0.6883, texture_seed: 666026870}
  passage: {shape: cube, y: 0.8458, z: 2.0753, size: 1.273}
  mesh: meshes/wall_02.obj
- x: 18.9617
  thickness: 0.3
  appearance: {shade: 0.186, texture_seed: 506081794}
  passage: {shape: cube, y: 0.4876, z: 1.5483, size: 1.936}
  mesh: meshes/wall_03.obj
- x: 22.973
  thickness: 0.3
  appearance: {shade: 0.8435, texture_seed: 1523542866}
  passage: {shape: cube, y: 0.8275, z: 1.6347, size: 1.6258}
  mesh: meshes/wall_04.obj
- x: 27.8534
  thickness: 0.3
  appearance: {shade: 0.1426, texture_seed: 602040936}
  passage: {shape: cube, y: 0.8157, z: 1.3639, size: 1.5475}
  mesh: meshes/wall_05.obj
- x: 32.9122
  thickness: 0.3
  appearance: {shade: 0.8195, texture_seed: 1894763603}
  passage: {shape: cube, y: 0.3423, z: 2.7309, size: 2.0886}
  mesh: meshes/wall_06.obj
- x: 36.1776
  thickness: 0.3
  appearance: {shade: 0.2517, texture_seed: 1930486696}
  passage: {shape: cube, y: -0.6404, z: 2.6397, size: 1.8152}
  mesh: meshes/wall_07.obj
- x: 42.0481
  thickness: 0.3
  appearance: {shade: 0.8401, texture_seed: 1343772517}
  passage: {shape: sphere, y: -0.633, z: 1.4478, size: 2.0628}
  mesh: meshes/wall_08.obj
