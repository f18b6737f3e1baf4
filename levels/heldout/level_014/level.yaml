format_version: 1
name: level_014
seed: 4000
corridor: {length: 18.2292, width: 6.0, height: 4.0, shade: 0.5823}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.2292
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8172, texture_seed: 1322619708}
  passage: {shape: sphere, y: -0.7141, z: 2.1631, size: 2.2848}
  mesh: meshes/wall_00.obj
- x: 6.732
  thickness: 0.3
  appearance: {shade: 0.2317, texture_seed: 1564052291}
  passage: {shape: cube, y: -0.8641, z: 1.778, size: 2.2589}
  mesh: meshes/wall_01.obj
- x: 11.6567
  thickness: 0.3
  appearance: {shade: 0.7569, texture_seed: 1734751862}
  passage: {shape: sphere, y: -0.507, z: 2.044, size: 2.0561}
  mesh: meshes/wall_02.obj
- x: 15.6792
  thickness: 0.3
  appearance: {shade: 0.1889, texture_seed: 867724307}
  passage: {shape: sphere, y: -0.0398, z: 1.9584, size: 2.0006}
  mesh: meshes/wall_03.obj
