format_version: 1
name: level_057
seed: 5000
corridor: {length: 47.8085, width: 6.0, height: 4.0, shade: 0.497}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 45.8085
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7976, texture_seed: 620353180}
  passage: {shape: cube, y: 0.8697, z: 2.6685, size: 1.6424}
  mesh: meshes/wall_00.obj
- x: 8.4605
  thickness: 0.3
  appearance: {shade: 0.1715, texture_seed: 1553025401}
  passage: {shape: cube, y: -0.9875, z: 1.5424, size: 2.1698}
  mesh: meshes/wall_01.obj
- x: 11.9313
  thickness: 0.3
  appearance: {shade: 0.8039, texture_seed: 1559977638}
  passage: {shape: sphere, y: -0.8988, z: 2.0269, size: 1.0645}
  mesh: meshes/wall_02.obj
- x: 17.4986
  thickness: 0.3
  appearance: {shade: 0.1233, texture_seed: 604056768}
  passage: {shape: cube, y: 1.4463, z: 2.446, size: 1.239}
  mesh: meshes/wall_03.obj
- x: 23.4069
  thickness: 0.3
  appearance: {shade: 0.6169, texture_seed: 1541805482}
  passage: {shape: cube, y: -0.5187, z: 2.6642, size: 2.1243}
  mesh: meshes/wall_04.obj
- x: 28.7585
  thickness: 0.3
  appearance: {shade: 0.1006, texture_seed: 1586413599}
  passage: {shape: sphere, y: 0.918, z: 1.7753, size: 2.2584}
  mesh: meshes/wall_05.obj
- x: 34.7574
  thickness: 0.3
  appearance: {shade: 0.8826, texture_seed: 296699434}
  passage: {shape: cube, y: 1.3979, z: 2.2284, size: 1.7324}
  mesh: meshes/wall_06.obj
- x: 40.038
  thickness: 0.3
  appearance: {shade: 0.1488, texture_seed: 574619127}
  passage: {shape: cube, y: 0.4637, z: 2.1021, size: 2.3768}
  mesh: meshes/wall_07.obj
- x: 45.2585
  thickness: 0.3
  appearance: {shade: 0.7928, texture_seed: 487451381}
  passage: {shape: sphere, y: -0.7689, z: 1.3947, size: 1.2027}
  mesh: meshes/wall_08.obj
