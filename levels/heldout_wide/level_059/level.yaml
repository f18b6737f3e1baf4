format_version: 1
name: level_059
seed: 5000
corridor: {length: 54.3574, width: 6.0, height: 4.0, shade: 0.6632}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 52.3574
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2377, texture_seed: 1977510997}
  passage: {shape: cube, y: -1.2126, z: 1.7755, size: 2.366}
  mesh: meshes/wall_00.obj
- x: 8.8403
  thickness: 0.3
  appearance: {shade: 0.6595, texture_seed: 1324659863}
  passage: {shape: cube, y: -0.8742, z: 2.5865, size: 1.7627}
  mesh: meshes/wall_01.obj
- x: 14.2311
  thickness: 0.3
  appearance: {shade: 0.1245, texture_seed: 1421036863}
  passage: {shape: cube, y: -1.4483, z: 1.8782, size: 1.6883}
  mesh: meshes/wall_02.obj
- x: 18.4849
  thickness: 0.3
  appearance: {shade: 0.5803, texture_seed: 781729159}
  passage: {shape: sphere, y: -1.2915, z: 1.7259, size: 1.2423}
  mesh: meshes/wall_03.obj
- x: 21.6699
  thickness: 0.3
  appearance: {shade: 0.3137, texture_seed: 664557458}
  passage: {shape: sphere, y: -1.1848, z: 2.1782, size: 1.6544}
  mesh: meshes/wall_04.obj
- x: 25.3085
  thickness: 0.3
  appearance: {shade: 0.6764, texture_seed: 867225556}
  passage: {shape: cube, y: 1.3049, z: 2.6252, size: 2.0148}
  mesh: meshes/wall_05.obj
- x: 28.8088
  thickness: 0.3
  appearance: {shade: 0.2343, texture_seed: 185443765}
  passage: {shape: sphere, y: -0.6095, z: 2.4492, size: 1.2958}
  mesh: meshes/wall_06.obj
- x: 32.4402
  thickness: 0.3
  appearance: {shade: 0.7952, texture_seed: 110902396}
  passage: {shape: cube, y: -0.648, z: 2.4642, size: 1.319}
  mesh: meshes/wall_07.obj
- x: 38.0954
  thickness: 0.3
  appearance: {shade: 0.2022, texture_seed: 123700209}
  passage: {shape: sphere, y: 1.078, z: 2.3576, size: 1.7875}
  mesh: meshes/wall_08.obj
- x: 42.0406
  thickness: 0.3
  appearance: {shade: 0.6548, texture_seed: 1568552680}
  passage: {shape: sphere, y: -0.565, z: 2.4385, size: 1.3016}
  mesh: meshes/wall_09.obj
- x: 47.0809
  thickness: 0.3
  appearance: {shade: 0.2235, texture_seed: 243624254}
  passage: {shape: sphere, y: -0.0797, z: 1.3593, size: 1.9578}
  mesh: meshes/wall_10.obj
- x: 51.8074
  thickness: 0.3
  appearance: {shade: 0.8653, texture_seed: 303514351}
  passage: {shape: cube, y: -0.0379, z: 2.5297, size: 1.9115}
  mesh: meshes/wall_11.obj
