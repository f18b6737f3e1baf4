format_version: 1
name: level_188
seed: 5000
corridor: {length: 18.9713, width: 6.0, height: 4.0, shade: 0.5895}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 16.9713
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1718, texture_seed: 1490884767}
  passage: {shape: sphere, y: 1.2133, z: 2.2951, size: 2.2395}
  mesh: meshes/wall_00.obj
- x: 7.3801
  thickness: 0.3
  appearance: {shade: 0.8416, texture_seed: 323508353}
  passage: {shape: sphere, y: -0.3122, z: 2.0354, size: 2.1879}
  mesh: meshes/wall_01.obj
- x: 10.4571
  thickness: 0.3
  appearance: {shade: 0.2523, texture_seed: 1785232802}
  passage: {shape: sphere, y: -0.2417, z: 2.5264, size: 1.4306}
  mesh: meshes/wall_02.obj
- x: 16.4213
  thickness: 0.3
  appearance: {shade: 0.6411, texture_seed: 2077449446}
  passage: {shape: cube, y: -0.6475, z: 1.313, size: 2.0245}
  mesh: meshes/wall_03.obj
