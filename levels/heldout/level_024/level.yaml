format_version: 1
name: level_024
seed: 4000
corridor: {length: 21.9166, width: 6.0, height: 4.0, shade: 0.4142}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 19.9166
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1375, texture_seed: 1433483604}
  passage: {shape: sphere, y: 0.0795, z: 1.9633, size: 1.8626}
  mesh: meshes/wall_00.obj
- x: 6.7663
  thickness: 0.3
  appearance: {shade: 0.6169, texture_seed: 1877676893}
  passage: {shape: cube, y: 0.0864, z: 1.4934, size: 2.2809}
  mesh: meshes/wall_01.obj
- x: 10.8162
  thickness: 0.3
  appearance: {shade: 0.107, texture_seed: 645511950}
  passage: {shape: cube, y: 1.1436, z: 1.257, size: 2.0672}
  mesh: meshes/wall_02.obj
- x: 14.4221
  thickness: 0.3
  appearance: {shade: 0.5853, texture_seed: 1246604836}
  passage: {shape: sphere, y: 1.0186, z: 1.8266, size: 2.0759}
  mesh: meshes/wall_03.obj
- x: 19.3666
  thickness: 0.3
  appearance: {shade: 0.3485, texture_seed: 1488394920}
  passage: {shape: cube, y: 0.6067, z: 1.449, size: 2.1574}
  mesh: meshes/wall_04.obj
