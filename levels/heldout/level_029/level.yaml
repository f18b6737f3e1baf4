format_version: 1
name: level_029
seed: 4000
corridor: {length: 32.7361, width: 6.0, height: 4.0, shade: 0.6887}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.7361
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7129, texture_seed: 1202447670}
  passage: {shape: cube, y: -1.3035, z: 2.2631, size: 1.656}
  mesh: meshes/wall_00.obj
- x: 7.7489
  thickness: 0.3
  appearance: {shade: 0.2148, texture_seed: 159828619}
  passage: {shape: cube, y: -0.9179, z: 1.5544, size: 2.1447}
  mesh: meshes/wall_01.obj
- x: 12.7433
  thickness: 0.3
  appearance: {shade: 0.8482, texture_seed: 347759544}
  passage: {shape: cube, y: -1.4215, z: 1.8067, size: 2.3662}
  mesh: meshes/wall_02.obj
- x: 15.8783
  thickness: 0.3
  appearance: {shade: 0.3002, texture_seed: 1837658953}
  passage: {shape: cube, y: -0.2506, z: 1.5741, size: 1.7175}
  mesh: meshes/wall_03.obj
- x: 20.8215
  thickness: 0.3
  appearance: {shade: 0.7397, texture_seed: 1656826928}
  passage: {shape: sphere, y: -1.4067, z: 1.5002, size: 2.3728}
  mesh: meshes/wall_04.obj
- x: 25.2732
  thickness: 0.3
  appearance: {shade: 0.2527, texture_seed: 1834262156}
  passage: {shape: cube, y: -0.5465, z: 1.898, size: 1.6051}
  mesh: meshes/wall_05.obj
- x: 30.1861
  thickness: 0.3
  appearance: {shade: 0.7368, texture_seed: 1594134740}
  passage: {shape: cube, y: 0.2712, z: 2.3778, size: 1.796}
  mesh: meshes/wall_06.obj
