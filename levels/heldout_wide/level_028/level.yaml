format_version: 1
name: level_028
seed: 5000
corridor: {length: 54.4676, width: 6.0, height: 4.0, shade: 0.4524}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 52.4676
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.0948, texture_seed: 933564391}
  passage: {shape: cube, y: 0.0523, z: 2.7465, size: 2.0978}
  mesh: meshes/wall_00.obj
- x: 8.0764
  thickness: 0.3
  appearance: {shade: 0.7288, texture_seed: 534191011}
  passage: {shape: sphere, y: -1.344, z: 2.0289, size: 2.2486}
  mesh: meshes/wall_01.obj
- x: 11.1701
  thickness: 0.3
  appearance: {shade: 0.2926, texture_seed: 570297482}
  passage: {shape: cube, y: -0.4272, z: 2.5589, size: 2.2523}
  mesh: meshes/wall_02.obj
- x: 16.1057
  thickness: 0.3
  appearance: {shade: 0.8048, texture_seed: 1510787278}
  passage: {shape: sphere, y: 0.3975, z: 2.1152, size: 1.7015}
  mesh: meshes/wall_03.obj
- x: 20.8
  thickness: 0.3
  appearance: {shade: 0.0859, texture_seed: 2093617886}
  passage: {shape: sphere, y: 1.48, z: 2.0978, size: 1.7329}
  mesh: meshes/wall_04.obj
- x: 26.6156
  thickness: 0.3
  appearance: {shade: 0.5987, texture_seed: 2084872946}
  passage: {shape: sphere, y: 0.5437, z: 1.6789, size: 1.7093}
  mesh: meshes/wall_05.obj
- x: 29.8626
  thickness: 0.3
  appearance: {shade: 0.3209, texture_seed: 87823641}
  passage: {shape: sphere, y: -0.279, z: 1.9206, size: 2.036}
  mesh: meshes/wall_06.obj
- x: 33.818
  thickness: 0.3
  appearance: {shade: 0.8112, texture_seed: 1071896024}
  passage: {shape: sphere, y: 1.3842, z: 1.9688, size: 1.9753}
  mesh: meshes/wall_07.obj
- x: 38.1894
  thickness: 0.3
  appearance: {shade: 0.1605, texture_seed: 367310588}
  passage: {shape: cube, y: -0.6816, z: 1.6785, size: 1.2993}
  mesh: meshes/wall_08.obj
- x: 43.9869
  thickness: 0.3
  appearance: {shade: 0.605, texture_seed: 337889838}
  passage: {shape: cube, y: 0.8037, z: 1.8377, size: 2.2804}
  mesh: meshes/wall_09.obj
- x: 47.9949
  thickness: 0.3
  appearance: {shade: 0.2765, texture_seed: 929823017}
  passage: {shape: cube, y: -0.8238, z: 2.1468, size: 1.7269}
  mesh: meshes/wall_10.obj
- x: 51.9176
  thickness: 0.3
  appearance: {shade: 0.6365, texture_seed: 92006400}
  passage: {shape: sphere, y: 0.3861, z: 2.5355, size: 1.9397}
  mesh: meshes/wall_11.obj
