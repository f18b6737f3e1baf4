format_version: 1
name: level_174
seed: 5000
corridor: {length: 31.2723, width: 6.0, height: 4.0, shade: 0.6635}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 29.2723
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2718, texture_seed: 383506120}
  passage: {shape: sphere, y: 1.0586, z: 1.5595, size: 1.771}
  mesh: meshes/wall_00.obj
- x: 8.2665
  thickness: 0.3
  appearance: {shade: 0.8062, texture_seed: 610424333}
  passage: {shape: sphere, y: 1.2726, z: 1.2074, size: 1.6931}
  mesh: meshes/wall_01.obj
- x: 13.8338
  thickness: 0.3
  appearance: {shade: 0.2699, texture_seed: 1327974027}
  passage: {shape: cube, y: -1.4987, z: 2.2741, size: 2.1808}
  mesh: meshes/wall_02.obj
- x: 19.7177
  thickness: 0.3
  appearance: {shade: 0.769, texture_seed: 1247442982}
  passage: {shape: sphere, y: -0.3848, z: 2.2852, size: 1.7103}
  mesh: meshes/wall_03.obj
- x: 22.8321
  thickness: 0.3
  appearance: {shade: 0.1978, texture_seed: 2031569624}
  passage: {shape: sphere, y: -1.0585, z: 2.0848, size: 2.379}
  mesh: meshes/wall_04.obj
- x: 28.7223
  thickness: 0.3
  appearance: {shade: 0.632, texture_seed: 1777333442}
  passage: {shape: cube, y: 0.1256, z: 1.86, size: 1.4591}
  mesh: meshes/wall_05.obj
