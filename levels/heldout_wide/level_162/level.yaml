format_version: 1
name: level_162
seed: 5000
corridor: {length: 28.8443, width: 6.0, height: 4.0, shade: 0.4593}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 26.8443
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.1829, texture_seed: 2041836780}
  passage: {shape: cube, y: -1.0987, z: 1.2206, size: 1.8533}
  mesh: meshes/wall_00.obj
- x: 8.5731
  thickness: 0.3
  appearance: {shade: 0.8169, texture_seed: 1341219038}
  passage: {shape: sphere, y: -1.4456, z: 1.945, size: 2.1462}
  mesh: meshes/wall_01.obj
- x: 14.3209
  thickness: 0.3
  appearance: {shade: 0.2147, texture_seed: 1572129688}
  passage: {shape: cube, y: -0.959, z: 2.7537, size: 1.3291}
  mesh: meshes/wall_02.obj
- x: 17.4295
  thickness: 0.3
  appearance: {shade: 0.8926, texture_seed: 1849074634}
  passage: {shape: cube, y: 1.2085, z: 2.3139, size: 1.6932}
  mesh: meshes/wall_03.obj
- x: 22.8236
  thickness: 0.3
  appearance: {shade: 0.1746, texture_seed: 1070459879}
  passage: {shape: sphere, y: -0.3448, z: 1.5108, size: 1.1926}
  mesh: meshes/wall_04.obj
- x: 26.2943
  thickness: 0.3
  appearance: {shade: 0.8518, texture_seed: 1745258738}
  passage: {shape: cube, y: 0.6888, z: 1.5599, size: 1.6797}
  mesh: meshes/wall_05.obj
