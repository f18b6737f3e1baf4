format_version: 1
name: level_000
seed: 1000
corridor: {length: 22.15, width: 6.0, height: 4.0, shade: 0.55}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 20.15
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1606, texture_seed: 1080082184}
  passage: {shape: cube, y: 0.3115, z: 1.9535, size: 2.0}
  mesh: meshes/wall_00.obj
- x: 7.6
  thickness: 0.3
  appearance: {shade: 0.8187, texture_seed: 1135501360}
  passage: {shape: cube, y: 0.9117, z: 2.057, size: 2.0}
  mesh: meshes/wall_01.obj
- x: 11.6
  thickness: 0.3
  appearance: {shade: 0.254, texture_seed: 255174143}
  passage: {shape: cube, y: 0.0512, z: 2.7753, size: 2.0}
  mesh: meshes/wall_02.obj
- x: 15.6
  thickness: 0.3
  appearance: {shade: 0.8442, texture_seed: 602117542}
  passage: {shape: cube, y: 0.4175, z: 2.7165, size: 2.0}
  mesh: meshes/wall_03.obj
- x: 19.6
  thickness: 0.3
  appearance: {shade: 0.1782, texture_seed: 2117430385}
  passage: {shape: cube, y: 0.2383, z: 1.932, size: 2.0}
  mesh: meshes/wall_04.obj
