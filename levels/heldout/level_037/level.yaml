format_version: 1
name: level_037
seed: 4000
corridor: {length: 18.6026, width: 6.0, height: 4.0, shade: 0.5981}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.6026
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7692, texture_seed: 1740081326}
  passage: {shape: cube, y: -0.07, z: 1.8108, size: 2.3674}
  mesh: meshes/wall_00.obj
- x: 7.0817
  thickness: 0.3
  appearance: {shade: 0.2014, texture_seed: 1407214362}
  passage: {shape: sphere, y: 0.4441, z: 1.5568, size: 2.2778}
  mesh: meshes/wall_01.obj
- x: 11.3204
  thickness: 0.3
  appearance: {shade: 0.6276, texture_seed: 1631216161}
  passage: {shape: cube, y: -0.6729, z: 1.5922, size: 2.3935}
  mesh: meshes/wall_02.obj
- x: 16.0526
  thickness: 0.3
  appearance: {shade: 0.1407, texture_seed: 1140223931}
  passage: {shape: sphere, y: -1.3445, z: 2.0129, size: 2.22}
  mesh: meshes/wall_03.obj
