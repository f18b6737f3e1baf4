format_version: 1
name: level_022
seed: 4000
corridor: {length: 18.2958, width: 6.0, height: 4.0, shade: 0.6216}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.2958
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8307, texture_seed: 196195395}
  passage: {shape: sphere, y: 1.3764, z: 2.0939, size: 1.7985}
  mesh: meshes/wall_00.obj
- x: 7.0193
  thickness: 0.3
  appearance: {shade: 0.0863, texture_seed: 957248444}
  passage: {shape: cube, y: 0.5318, z: 1.589, size: 2.0047}
  mesh: meshes/wall_01.obj
- x: 11.6259
  thickness: 0.3
  appearance: {shade: 0.7529, texture_seed: 1749972640}
  passage: {shape: cube, y: 1.3356, z: 1.5707, size: 1.6135}
  mesh: meshes/wall_02.obj
- x: 15.7458
  thickness: 0.3
  appearance: {shade: 0.2851, texture_seed: 22829169}
  passage: {shape: cube, y: 1.1657, z: 1.9118, size: 1.8696}
  mesh: meshes/wall_03.obj
