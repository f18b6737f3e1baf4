format_version: 1
name: level_077
seed: 5000
corridor: {length: 26.3807, width: 6.0, height: 4.0, shade: 0.5836}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 24.3807
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2284, texture_seed: 1106538137}
  passage: {shape: cube, y: -1.2171, z: 1.9589, size: 1.1017}
  mesh: meshes/wall_00.obj
- x: 6.8293
  thickness: 0.3
  appearance: {shade: 0.8681, texture_seed: 758240125}
  passage: {shape: sphere, y: -0.4783, z: 1.2261, size: 2.0473}
  mesh: meshes/wall_01.obj
- x: 11.1087
  thickness: 0.3
  appearance: {shade: 0.2352, texture_seed: 1535475410}
  passage: {shape: sphere, y: 0.82, z: 2.7439, size: 1.6753}
  mesh: meshes/wall_02.obj
- x: 14.6386
  thickness: 0.3
  appearance: {shade: 0.5998, texture_seed: 1302816741}
  passage: {shape: sphere, y: 0.4764, z: 2.0105, size: 2.3417}
  mesh: meshes/wall_03.obj
- x: 19.5467
  thickness: 0.3
  appearance: {shade: 0.1492, texture_seed: 1776881262}
  passage: {shape: sphere, y: -0.9441, z: 2.7801, size: 1.1578}
  mesh: meshes/wall_04.obj
- x: 23.8307
  thickness: 0.3
  appearance: {shade: 0.8582, texture_seed: 1986337636}
  passage: {shape: cube, y: -0.5503, z: 1.4822, size: 1.675}
  mesh: meshes/wall_05.obj
