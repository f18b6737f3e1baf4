format_version: 1
name: level_135
seed: 5000
corridor: {length: 40.0088, width: 6.0, height: 4.0, shade: 0.4228}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 38.0088
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1971, texture_seed: 569164502}
  passage: {shape: sphere, y: 1.1653, z: 2.1703, size: 1.1668}
  mesh: meshes/wall_00.obj
- x: 7.6422
  thickness: 0.3
  appearance: {shade: 0.7934, texture_seed: 96383248}
  passage: {shape: cube, y: 0.97, z: 2.5828, size: 1.0582}
  mesh: meshes/wall_01.obj
- x: 13.2155
  thickness: 0.3
  appearance: {shade: 0.215, texture_seed: 1953693092}
  passage: {shape: cube, y: -1.4662, z: 2.4652, size: 2.182}
  mesh: meshes/wall_02.obj
- x: 18.4549
  thickness: 0.3
  appearance: {shade: 0.6872, texture_seed: 1291775052}
  passage: {shape: sphere, y: -0.4672, z: 2.108, size: 2.2292}
  mesh: meshes/wall_03.obj
- x: 23.5929
  thickness: 0.3
  appearance: {shade: 0.2256, texture_seed: 1936400236}
  passage: {shape: sphere, y: -1.3781, z: 1.9511, size: 2.3788}
  mesh: meshes/wall_04.obj
- x: 27.7818
  thickness: 0.3
  appearance: {shade: 0.7111, texture_seed: 1911484888}
  passage: {shape: sphere, y: -1.2985, z: 1.2023, size: 1.0721}
  mesh: meshes/wall_05.obj
- x: 31.8776
  thickness: 0.3
  appearance: {shade: 0.1015, texture_seed: 838269809}
  passage: {shape: sphere, y: 0.0702, z: 1.4658, size: 2.3813}
  mesh: meshes/wall_06.obj
- x: 37.4588
  thickness: 0.3
  appearance: {shade: 0.7648, texture_seed: 1765009611}
  passage: {shape: sphere, y: 1.2528, z: 1.2392, size: 1.1292}
  mesh: meshes/wall_07.obj
