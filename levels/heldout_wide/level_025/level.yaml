format_version: 1
name: level_025
seed: 5000
corridor: {length: 37.5679, width: 6.0, height: 4.0, shade: 0.4581}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 35.5679
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1361, texture_seed: 252202381}
  passage: {shape: sphere, y: -0.0553, z: 1.7296, size: 2.218}
  mesh: meshes/wall_00.obj
- x: 9.4413
  thickness: 0.3
  appearance: {shade: 0.8386, texture_seed: 504243932}
  passage: {shape: sphere, y: -0.6271, z: 1.7338, size: 1.8616}
  mesh: meshes/wall_01.obj
- x: 14.3256
  thickness: 0.3
  appearance: {shade: 0.249, texture_seed: 1153146201}
  passage: {shape: cube, y: 1.3466, z: 1.3773, size: 1.9551}
  mesh: meshes/wall_02.obj
- x: 17.3585
  thickness: 0.3
  appearance: {shade: 0.6098, texture_seed: 472259494}
  passage: {shape: sphere, y: 0.31, z: 1.7916, size: 1.7037}
  mesh: meshes/wall_03.obj
- x: 22.1316
  thickness: 0.3
  appearance: {shade: 0.1691, texture_seed: 280015246}
  passage: {shape: cube, y: 0.2964, z: 2.0547, size: 1.0511}
  mesh: meshes/wall_04.obj
- x: 27.5198
  thickness: 0.3
  appearance: {shade: 0.7492, texture_seed: 1100632440}
  passage: {shape: cube, y: 0.6653, z: 2.4228, size: 1.8999}
  mesh: meshes/wall_05.obj
- x: 30.5636
  thickness: 0.3
  appearance: {shade: 0.136, texture_seed: 375154265}
  passage: {shape: sphere, y: -0.306, z: 2.1898, size: 2.1647}
  mesh: meshes/wall_06.obj
- x: 35.0179
  thickness: 0.3
  appearance: {shade: 0.7987, texture_seed: 539299923}
  passage: {shape: sphere, y: 0.8161, z: 1.7036, size: 1.5729}
  mesh: meshes/wall_07.obj
