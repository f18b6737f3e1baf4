format_version: 1
name: level_120
seed: 5000
corridor: {length: 65.5124, width: 6.0, height: 4.0, shade: 0.4036}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 63.5124
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6899, texture_seed: 271169385}
  passage: {shape: cube, y: 1.3488, z: 2.7732, size: 1.4093}
  mesh: meshes/wall_00.obj
- x: 8.145
  thickness: 0.3
  appearance: {shade: 0.2566, texture_seed: 1668166697}
  passage: {shape: sphere, y: 0.4353, z: 2.6107, size: 2.3283}
  mesh: meshes/wall_01.obj
- x: 12.5501
  thickness: 0.3
  appearance: {shade: 0.5976, texture_seed: 264353400}
  passage: {shape: cube, y: 0.5839, z: 1.5036, size: 2.3691}
  mesh: meshes/wall_02.obj
- x: 15.9195
  thickness: 0.3
  appearance: {shade: 0.1441, texture_seed: 77612471}
  passage: {shape: cube, y: 0.3299, z: 2.413, size: 2.1988}
  mesh: meshes/wall_03.obj
- x: 19.2176
  thickness: 0.3
  appearance: {shade: 0.8731, texture_seed: 737957992}
  passage: {shape: cube, y: -0.8941, z: 2.0848, size: 1.6376}
  mesh: meshes/wall_04.obj
- x: 24.67
  thickness: 0.3
  appearance: {shade: 0.3448, texture_seed: 2089661810}
  passage: {shape: cube, y: 0.7472, z: 2.5231, size: 1.2454}
  mesh: meshes/wall_05.obj
- x: 28.2184
  thickness: 0.3
  appearance: {shade: 0.8831, texture_seed: 1598816582}
  passage: {shape: sphere, y: -0.8319, z: 1.8788, size: 2.2022}
  mesh: meshes/wall_06.obj
- x: 32.4474
  thickness: 0.3
  appearance: {shade: 0.1391, texture_seed: 1587870289}
  passage: {shape: sphere, y: -0.6969, z: 2.2671, size: 2.1092}
  mesh: meshes/wall_07.obj
- x: 36.7252
  thickness: 0.3
  appearance: {shade: 0.8064, texture_seed: 118901345}
  passage: {shape: sphere, y: 0.8688, z: 1.8936, size: 2.3596}
  mesh: meshes/wall_08.obj
- x: 40.3333
  thickness: 0.3
  appearance: {shade: 0.1962, texture_seed: 441903488}
  passage: {shape: sphere, y: -0.2955, z: 2.1329, size: 1.3738}
  mesh: meshes/wall_09.obj
- x: 45.4685
  thickness: 0.3
  appearance: {shade: 0.8154, texture_seed: 795578855}
  passage: {shape: cube, y: 0.8156, z: 2.1095, size: 1.975}
  mesh: meshes/wall_10.obj
- x: 48.8606
  thickness: 0.3
  appearance: {shade: 0.1664, texture_seed: 2074092739}
  passage: {shape: cube, y: 0.6921, z: 1.9072, size: 1.0603}
  mesh: meshes/wall_11.obj
- x: 53.8113
  thickness: 0.3
  appearance: {shade: 0.7924, texture_seed: 289859481}
  passage: {shape: cube, y: -0.0682, z: 1.4732, size: 1.7288}
  mesh: meshes/wall_12.obj
- x: 57.013
  thickness: 0.3
  appearance: {shade: 0.0982, texture_seed: 1637121873}
  passage: {shape: sphere, y: -0.7776, z: 1.2114, size: 1.2841}
  mesh: meshes/wall_13.obj
- x: 62.9624
  thickness: 0.3
  appearance: {shade: 0.6734, texture_seed: 1241582528}
  passage: {shape: sphere, y: -0.0207, z: 2.6317, size: 1.7802}
  mesh: meshes/wall_14.obj
