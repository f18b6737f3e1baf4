format_version: 1
name: level_076
seed: 4000
corridor: {length: 35.4246, width: 6.0, height: 4.0, shade: 0.6102}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 33.4246
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.3494, texture_seed: 1766227962}
  passage: {shape: cube, y: -0.6941, z: 1.6531, size: 2.1775}
  mesh: meshes/wall_00.obj
- x: 7.1815
  thickness: 0.3
  appearance: {shade: 0.7524, texture_seed: 1340639392}
  passage: {shape: sphere, y: -0.0812, z: 2.0746, size: 2.0538}
  mesh: meshes/wall_01.obj
- x: 10.9844
  thickness: 0.3
  appearance: {shade: 0.2654, texture_seed: 897023315}
  passage: {shape: cube, y: -1.2761, z: 2.5958, size: 2.2863}
  mesh: meshes/wall_02.obj
- x: 14.8423
  thickness: 0.3
  appearance: {shade: 0.6347, texture_seed: 1357749957}
  passage: {shape: sphere, y: -0.1944, z: 2.4258, size: 2.0208}
  mesh: meshes/wall_03.obj
- x: 19.7075
  thickness: 0.3
  appearance: {shade: 0.1332, texture_seed: 280927797}
  passage: {shape: cube, y: -1.3087, z: 2.2649, size: 1.9543}
  mesh: meshes/wall_04.obj
- x: 24.476
  thickness: 0.3
  appearance: {shade: 0.8491, texture_seed: 133695629}
  passage: {shape: sphere, y: -0.9927, z: 2.7445, size: 1.7089}
  mesh: meshes/wall_05.obj
- x: 28.9478
  thickness: 0.3
  appearance: {shade: 0.357, texture_seed: 1562959395}
  passage: {shape: cube, y: -0.2258, z: 2.4759, size: 1.6515}
  mesh: meshes/wall_06.obj
- x: 32.8746
  thickness: 0.3
  appearance: {shade: 0.6439, texture_seed: 1084785036}
  passage: {shape: sphere, y: 0.8019, z: 1.9472, size: 1.9361}
  mesh: meshes/wall_07.obj
