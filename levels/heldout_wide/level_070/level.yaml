format_version: 1
name: level_070
seed: 5000
corridor: {length: 56.7894, width: 6.0, height: 4.0, shade: 0.4099}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 54.7894
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.5898, texture_seed: 890167724}
  passage: {shape: sphere, y: -0.1799, z: 1.3988, size: 1.3647}
  mesh: meshes/wall_00.obj
- x: 6.7706
  thickness: 0.3
  appearance: {shade: 0.103, texture_seed: 82372004}
  passage: {shape: sphere, y: -1.3319, z: 2.2288, size: 2.3851}
  mesh: meshes/wall_01.obj
- x: 10.1681
  thickness: 0.3
  appearance: {shade: 0.6496, texture_seed: 52996123}
  passage: {shape: cube, y: -0.1759, z: 2.2519, size: 1.7365}
  mesh: meshes/wall_02.obj
- x: 14.4135
  thickness: 0.3
  appearance: {shade: 0.2685, texture_seed: 1347296336}
  passage: {shape: cube, y: -0.3652, z: 1.4535, size: 1.2507}
  mesh: meshes/wall_03.obj
- x: 19.6613
  thickness: 0.3
  appearance: {shade: 0.7326, texture_seed: 1067013939}
  passage: {shape: cube, y: 0.4478, z: 1.4859, size: 2.0321}
  mesh: meshes/wall_04.obj
- x: 24.8754
  thickness: 0.3
  appearance: {shade: 0.2803, texture_seed: 1714581078}
  passage: {shape: sphere, y: 0.4206, z: 2.0603, size: 1.0965}
  mesh: meshes/wall_05.obj
- x: 28.4366
  thickness: 0.3
  appearance: {shade: 0.7342, texture_seed: 533519837}
  passage: {shape: sphere, y: -0.7857, z: 1.8999, size: 1.4806}
  mesh: meshes/wall_06.obj
- x: 34.3334
  thickness: 0.3
  appearance: {shade: 0.2392, texture_seed: 1973267444}
  passage: {shape: sphere, y: 1.3279, z: 1.3731, size: 1.9462}
  mesh: meshes/wall_07.obj
- x: 37.7047
  thickness: 0.3
  appearance: {shade: 0.8335, texture_seed: 1061407096}
  passage: {shape: cube, y: 0.527, z: 2.368, size: 2.3667}
  mesh: meshes/wall_08.obj
- x: 43.3787
  thickness: 0.3
  appearance: {shade: 0.221, texture_seed: 1206392904}
  passage: {shape: sphere, y: 0.915, z: 2.1444, size: 2.334}
  mesh: meshes/wall_09.obj
- x: 48.9212
  thickness: 0.3
  appearance: {shade: 0.8015, texture_seed: 867991085}
  passage: {shape: sphere, y: -0.4379, z: 2.5272, size: 2.0492}
  mesh: meshes/wall_10.obj
- x: 54.2394
  thickness: 0.3
  appearance: {shade: 0.1558, texture_seed: 11287727}
  passage: {shape: cube, y: -0.3313, z: 2.3671, size: 2.197}
  mesh: meshes/wall_11.obj
