format_version: 1
name: level_095
seed: 5000
corridor: {length: 37.7639, width: 6.0, height: 4.0, shade: 0.6283}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 35.7639
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7786, texture_seed: 650538206}
  passage: {shape: sphere, y: 0.4038, z: 2.3413, size: 1.6522}
  mesh: meshes/wall_00.obj
- x: 7.5998
  thickness: 0.3
  appearance: {shade: 0.1681, texture_seed: 76355400}
  passage: {shape: cube, y: -0.9339, z: 1.4506, size: 1.7909}
  mesh: meshes/wall_01.obj
- x: 10.7508
  thickness: 0.3
  appearance: {shade: 0.7473, texture_seed: 1739405177}
  passage: {shape: sphere, y: -0.6231, z: 1.7546, size: 1.7925}
  mesh: meshes/wall_02.obj
- x: 13.8127
  thickness: 0.3
  appearance: {shade: 0.1249, texture_seed: 1845964857}
  passage: {shape: sphere, y: 1.4233, z: 2.4062, size: 1.0967}
  mesh: meshes/wall_03.obj
- x: 17.882
  thickness: 0.3
  appearance: {shade: 0.6301, texture_seed: 289047889}
  passage: {shape: cube, y: 0.7199, z: 1.7109, size: 1.1049}
  mesh: meshes/wall_04.obj
- x: 22.7811
  thickness: 0.3
  appearance: {shade: 0.085, texture_seed: 1842323080}
  passage: {shape: sphere, y: 1.1501, z: 1.3198, size: 1.9956}
  mesh: meshes/wall_05.obj
- x: 27.646
  thickness: 0.3
  appearance: {shade: 0.7878, texture_seed: 1304234965}
  passage: {shape: cube, y: 0.187, z: 2.3125, size: 1.1643}
  mesh: meshes/wall_06.obj
- x: 31.2692
  thickness: 0.3
  appearance: {shade: 0.2583, texture_seed: 553943391}
  passage: {shape: sphere, y: -0.6546, z: 1.5887, size: 1.1549}
  mesh: meshes/wall_07.obj
- x: 35.2139
  thickness: 0.3
  appearance: {shade: 0.7795, texture_seed: 1581684506}
  passage: {shape: sphere, y: 1.2464, z: 1.5923, size: 1.5746}
  mesh: meshes/wall_08.obj
