format_version: 1
name: level_038
seed: 4000
corridor: {length: 33.2, width: 6.0, height: 4.0, shade: 0.424}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 31.2
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.8728, texture_seed: 881961898}
  passage: {shape: sphere, y: -0.2669, z: 1.6807, size: 1.7809}
  mesh: meshes/wall_00.obj
- x: 7.8214
  thickness: 0.3
  appearance: {shade: 0.2499, texture_seed: 628589905}
  passage: {shape: sphere, y: -0.088, z: 1.9673, size: 1.6086}
  mesh: meshes/wall_01.obj
- x: 12.2716
  thickness: 0.3
  appearance: {shade: 0.8058, texture_seed: 1814736763}
  passage: {shape: sphere, y: -0.8053, z: 2.0895, size: 2.3101}
  mesh: meshes/wall_02.obj
- x: 15.5784
  thickness: 0.3
  appearance: {shade: 0.3486, texture_seed: 1989794414}
  passage: {shape: cube, y: -1.35, z: 2.0204, size: 2.0059}
  mesh: meshes/wall_03.obj
- x: 18.9967
  thickness: 0.3
  appearance: {shade: 0.8808, texture_seed: 200159983}
  passage: {shape: sphere, y: -0.3492, z: 2.0184, size: 2.1338}
  mesh: meshes/wall_04.obj
- x: 23.3841
  thickness: 0.3
  appearance: {shade: 0.2525, texture_seed: 487756544}
  passage: {shape: cube, y: -0.2552, z: 1.7162, size: 2.3684}
  mesh: meshes/wall_05.obj
- x: 27.4464
  thickness: 0.3
  appearance: {shade: 0.6065, texture_seed: 1257281773}
  passage: {shape: sphere, y: -0.0796, z: 1.816, size: 2.1215}
  mesh: meshes/wall_06.obj
- x: 30.65
  thickness: 0.3
  appearance: {shade: 0.2966, texture_seed: 745652582}
  passage: {shape: sphere, y: 0.5102, z: 1.8959, size: 2.3708}
  mesh: meshes/wall_07.obj
