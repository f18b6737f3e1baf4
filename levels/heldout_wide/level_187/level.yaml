format_version: 1
name: level_187
seed: 5000
corridor: {length: 52.6624, width: 6.0, height: 4.0, shade: 0.5419}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 50.6624
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8652, texture_seed: 906061007}
  passage: {shape: cube, y: -1.4386, z: 2.0951, size: 2.1902}
  mesh: meshes/wall_00.obj
- x: 9.0664
  thickness: 0.3
  appearance: {shade: 0.2074, texture_seed: 1113872863}
  passage: {shape: sphere, y: -0.5927, z: 1.2214, size: 1.2436}
  mesh: meshes/wall_01.obj
- x: 12.4088
  thickness: 0.3
  appearance: {shade: 0.8472, texture_seed: 1426371567}
  passage: {shape: cube, y: 0.4807, z: 2.4724, size: 2.072}
  mesh: meshes/wall_02.obj
- x: 17.1149
  thickness: 0.3
  appearance: {shade: 0.1699, texture_seed: 921506935}
  passage: {shape: sphere, y: -0.0759, z: 1.3147, size: 1.7682}
  mesh: meshes/wall_03.obj
- x: 21.3633
  thickness: 0.3
  appearance: {shade: 0.7474, texture_seed: 394217878}
  passage: {shape: sphere, y: -1.0281, z: 1.4206, size: 1.3169}
  mesh: meshes/wall_04.obj
- x: 25.1388
  thickness: 0.3
  appearance: {shade: 0.1616, texture_seed: 1904344844}
  passage: {shape: sphere, y: 0.4907, z: 2.5305, size: 1.8655}
  mesh: meshes/wall_05.obj
- x: 30.8875
  thickness: 0.3
  appearance: {shade: 0.7397, texture_seed: 1998303562}
  passage: {shape: sphere, y: -0.6547, z: 2.268, size: 1.4728}
  mesh: meshes/wall_06.obj
- x: 36.0695
  thickness: 0.3
  appearance: {shade: 0.1317, texture_seed: 524931874}
  passage: {shape: sphere, y: 0.4275, z: 1.4313, size: 1.4255}
  mesh: meshes/wall_07.obj
- x: 41.1046
  thickness: 0.3
  appearance: {shade: 0.862, texture_seed: 834322192}
  passage: {shape: cube, y: 0.5935, z: 1.6998, size: 2.3799}
  mesh: meshes/wall_08.obj
- x: 46.489
  thickness: 0.3
  appearance: {shade: 0.3509, texture_seed: 655978173}
  passage: {shape: sphere, y: 1.0464, z: 1.5632, size: 1.1837}
  mesh: meshes/wall_09.obj
- x: 50.1124
  thickness: 0.3
  appearance: {shade: 0.7921, texture_seed: 725857112}
  passage: {shape: cube, y: -1.1497, z: 2.6906, size: 1.513}
  mesh: meshes/wall_10.obj
