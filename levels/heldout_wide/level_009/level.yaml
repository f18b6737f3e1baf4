format_version: 1
name: level_009
seed: 5000
corridor: {length: 72.5467, width: 6.0, height: 4.0, shade: 0.4667}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 70.5467
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8291, texture_seed: 604477739}
  passage: {shape: sphere, y: -0.7558, z: 2.3284, size: 2.3304}
  mesh: meshes/wall_00.obj
- x: 7.481
  thickness: 0.3
  appearance: {shade: 0.1824, texture_seed: 1303744144}
  passage: {shape: sphere, y: 0.8094, z: 2.1623, size: 1.1193}
  mesh: meshes/wall_01.obj
- x: 12.9045
  thickness: 0.3
  appearance: {shade: 0.8058, texture_seed: 634353742}
  passage: {shape: sphere, y: 1.3282, z: 2.0796, size: 1.732}
  mesh: meshes/wall_02.obj
- x: 18.503
  thickness: 0.3
  appearance: {shade: 0.3428, texture_seed: 687867765}
  passage: {shape: sphere, y: -1.1467, z: 2.4185, size: 1.5766}
  mesh: meshes/wall_03.obj
- x: 21.7392
  thickness: 0.3
  appearance: {shade: 0.6585, texture_seed: 1172777616}
  passage: {shape: sphere, y: 1.3456, z: 1.3861, size: 1.4969}
  mesh: meshes/wall_04.obj
- x: 27.6108
  thickness: 0.3
  appearance: {shade: 0.3245, texture_seed: 63043161}
  passage: {shape: sphere, y: -1.1583, z: 1.7745, size: 1.7819}
  mesh: meshes/wall_05.obj
- x: 31.7875
  thickness: 0.3
  appearance: {shade: 0.618, texture_seed: 1945865438}
  passage: {shape: sphere, y: 1.1474, z: 1.6758, size: 2.2629}
  mesh: meshes/wall_06.obj
- x: 34.9394
  thickness: 0.3
  appearance: {shade: 0.1302, texture_seed: 1284079391}
  passage: {shape: cube, y: -0.3629, z: 1.328, size: 1.4552}
  mesh: meshes/wall_07.obj
- x: 40.2011
  thickness: 0.3
  appearance: {shade: 0.8758, texture_seed: 1691548015}
  passage: {shape: cube, y: -0.3131, z: 1.8685, size: 1.1765}
  mesh: meshes/wall_08.obj
- x: 46.0268
  thickness: 0.3
  appearance: {shade: 0.0998, texture_seed: 287082935}
  passage: {shape: sphere, y: -0.4724, z: 1.9605, size: 1.8578}
  mesh: meshes/wall_09.obj
- x: 50.9783
  thickness: 0.3
  appearance: {shade: 0.8046, texture_seed: 1932313573}
  passage: {shape: sphere, y: -1.3817, z: 1.7349, size: 2.2275}
  mesh: meshes/wall_10.obj
- x: 55.8941
  thickness: 0.3
  appearance: {shade: 0.2089, texture_seed: 1924588143}
  passage: {shape: sphere, y: 0.3527, z: 1.9789, size: 1.1284}
  mesh: meshes/wall_11.obj
- x: 60.372
  thickness: 0.3
  appearance: {shade: 0.7383, texture_seed: 233687055}
  passage: {shape: sphere, y: 0.8899, z: 2.7224, size: 1.3038}
  mesh: meshes/wall_12.obj
- x: 64.3208
  thickness: 0.3
  appearance: {shade: 0.2904, texture_seed: 1392794578}
  passage: {shape: cube, y: 0.862, z: 2.3569, size: 1.401}
  mesh: meshes/wall_13.obj
- x: 69.9967
  thickness: 0.3
  appearance: {shade: 0.7398, texture_seed: 1889032381}
  passage: {shape: cube, y: 0.2952, z: 1.7006, size: 1.7684}
  mesh: meshes/wall_14.obj
