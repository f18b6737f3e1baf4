format_version: 1
name: level_015
seed: 4000
corridor: {length: 34.6821, width: 6.0, height: 4.0, shade: 0.5634}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 32.6821
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7616, texture_seed: 740157830}
  passage: {shape: sphere, y: -0.9334, z: 2.6275, size: 2.194}
  mesh: meshes/wall_00.obj
- x: 7.4743
  thickness: 0.3
  appearance: {shade: 0.2024, texture_seed: 733491851}
  passage: {shape: cube, y: -1.4452, z: 1.8314, size: 2.3134}
  mesh: meshes/wall_01.obj
- x: 12.399
  thickness: 0.3
  appearance: {shade: 0.6078, texture_seed: 332025710}
  passage: {shape: sphere, y: -1.0293, z: 1.2053, size: 2.0062}
  mesh: meshes/wall_02.obj
- x: 16.0619
  thickness: 0.3
  appearance: {shade: 0.2298, texture_seed: 1164048549}
  passage: {shape: cube, y: -1.1616, z: 1.4055, size: 2.0521}
  mesh: meshes/wall_03.obj
- x: 20.6174
  thickness: 0.3
  appearance: {shade: 0.8478, texture_seed: 422851993}
  passage: {shape: cube, y: -0.2334, z: 1.4231, size: 2.1438}
  mesh: meshes/wall_04.obj
- x: 24.6815
  thickness: 0.3
  appearance: {shade: 0.1398, texture_seed: 1789311281}
  passage: {shape: cube, y: 0.3518, z: 1.2515, size: 1.7626}
  mesh: meshes/wall_05.obj
- x: 28.0706
  thickness: 0.3
  appearance: {shade: 0.7037, texture_seed: 2053840245}
  passage: {shape: sphere, y: 0.7122, z: 1.9026, size: 2.3511}
  mesh: meshes/wall_06.obj
- x: 32.1321
  thickness: 0.3
  appearance: {shade: 0.1636, texture_seed: 882963985}
  passage: {shape: sphere, y: 0.8466, z: 1.7044, size: 2.3736}
  mesh: meshes/wall_07.obj
