format_version: 1
name: level_041
seed: 5000
corridor: {length: 28.4285, width: 6.0, height: 4.0, shade: 0.404}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.4285
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1373, texture_seed: 604864029}
  passage: {shape: sphere, y: 0.6582, z: 1.8148, size: 2.0446}
  mesh: meshes/wall_00.obj
- x: 8.6771
  thickness: 0.3
  appearance: {shade: 0.8795, texture_seed: 939252328}
  passage: {shape: cube, y: -1.1861, z: 1.7039, size: 1.8429}
  mesh: meshes/wall_01.obj
- x: 11.9397
  thickness: 0.3
  appearance: {shade: 0.1375, texture_seed: 1887489351}
  passage: {shape: sphere, y: 0.5749, z: 2.0465, size: 2.1255}
  mesh: meshes/wall_02.obj
- x: 16.828
  thickness: 0.3
  appearance: {shade: 0.8899, texture_seed: 1192833005}
  passage: {shape: sphere, y: 0.1022, z: 2.6083, size: 1.861}
  mesh: meshes/wall_03.obj
- x: 21.8204
  thickness: 0.3
  appearance: {shade: 0.2934, texture_seed: 1149116854}
  passage: {shape: cube, y: 1.4377, z: 1.8203, size: 1.5998}
  mesh: meshes/wall_04.obj
- x: 25.8785
  thickness: 0.3
  appearance: {shade: 0.7956, texture_seed: 1355164565}
  passage: {shape: sphere, y: -0.5923, z: 1.8337, size: 1.2574}
  mesh: meshes/wall_05.obj
