format_version: 1
name: level_067
seed: 5000
corridor: {length: 33.5951, width: 6.0, height: 4.0, shade: 0.4262}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.5951
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2777, texture_seed: 1760798128}
  passage: {shape: sphere, y: 0.6922, z: 2.6845, size: 1.2755}
  mesh: meshes/wall_00.obj
- x: 7.1523
  thickness: 0.3
  appearance: {shade: 0.6366, texture_seed: 1972925781}
  passage: {shape: sphere, y: -0.849, z: 1.7344, size: 2.0278}
  mesh: meshes/wall_01.obj
- x: 10.4604
  thickness: 0.3
  appearance: {shade: 0.1136, texture_seed: 1558734134}
  passage: {shape: cube, y: -0.2328, z: 1.617, size: 2.1118}
  mesh: meshes/wall_02.obj
- x: 14.5819
  thickness: 0.3
  appearance: {shade: 0.899, texture_seed: 1000533851}
  passage: {shape: sphere, y: 0.6097, z: 2.5779, size: 1.196}
  mesh: meshes/wall_03.obj
- x: 18.608
  thickness: 0.3
  appearance: {shade: 0.1761, texture_seed: 1482014179}
  passage: {shape: cube, y: -0.7084, z: 2.0625, size: 1.9702}
  mesh: meshes/wall_04.obj
- x: 22.8658
  thickness: 0.3
  appearance: {shade: 0.6179, texture_seed: 1201146908}
  passage: {shape: sphere, y: 0.2383, z: 2.0408, size: 1.4523}
  mesh: meshes/wall_05.obj
- x: 27.2342
  thickness: 0.3
  appearance: {shade: 0.161, texture_seed: 827059108}
  passage: {shape: sphere, y: -1.23, z: 2.274, size: 1.2253}
  mesh: meshes/wall_06.obj
- x: 31.0451
  thickness: 0.3
  appearance: {shade: 0.6714, texture_seed: 1591813609}
  passage: {shape: cube, y: 0.3863, z: 1.5995, size: 1.2973}
  mesh: meshes/wall_07.obj
