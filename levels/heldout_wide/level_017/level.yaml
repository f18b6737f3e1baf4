format_version: 1
name: level_017
seed: 5000
corridor: {length: 60.7612, width: 6.0, height: 4.0, shade: 0.5888}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 58.7612
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.7883, texture_seed: 862150451}
  passage: {shape: sphere, y: -0.706, z: 1.5234, size: 2.381}
  mesh: meshes/wall_00.obj
- x: 7.9986
  thickness: 0.3
  appearance: {shade: 0.3434, texture_seed: 2054188785}
  passage: {shape: cube, y: -0.3643, z: 2.4129, size: 1.7374}
  mesh: meshes/wall_01.obj
- x: 11.2199
  thickness: 0.3
  appearance: {shade: 0.8184, texture_seed: 1686428160}
  passage: {shape: sphere, y: -0.8353, z: 1.3659, size: 2.213}
  mesh: meshes/wall_02.obj
- x: 14.5218
  thickness: 0.3
  appearance: {shade: 0.2199, texture_seed: 1293143601}
  passage: {shape: cube, y: 0.5115, z: 1.4649, size: 1.7356}
  mesh: meshes/wall_03.obj
- x: 17.9655
  thickness: 0.3
  appearance: {shade: 0.5815, texture_seed: 615289930}
  passage: {shape: cube, y: 1.2365, z: 1.2955, size: 1.6972}
  mesh: meshes/wall_04.obj
- x: 21.6358
  thickness: 0.3
  appearance: {shade: 0.1902, texture_seed: 175256429}
  passage: {shape: cube, y: 1.4421, z: 1.5627, size: 1.3718}
  mesh: meshes/wall_05.obj
- x: 25.1765
  thickness: 0.3
  appearance: {shade: 0.7399, texture_seed: 1525687217}
  passage: {shape: cube, y: -1.2123, z: 2.0847, size: 1.3966}
  mesh: meshes/wall_06.obj
- x: 29.0934
  thickness: 0.3
  appearance: {shade: 0.1115, texture_seed: 448103997}
  passage: {shape: sphere, y: -0.3405, z: 1.268, size: 1.6152}
  mesh: meshes/wall_07.obj
- x: 34.0607
  thickness: 0.3
  appearance: {shade: 0.74, texture_seed: 262749600}
  passage: {shape: cube, y: 0.9774, z: 2.2632, size: 1.7081}
  mesh: meshes/wall_08.obj
- x: 38.6686
  thickness: 0.3
  appearance: {shade: 0.2444, texture_seed: 1282990883}
  passage: {shape: sphere, y: 0.9513, z: 1.2977, size: 1.3513}
  mesh: meshes/wall_09.obj
- x: 44.2585
  thickness: 0.3
  appearance: {shade: 0.7042, texture_seed: 2044191938}
  passage: {shape: cube, y: -0.6242, z: 1.7094, size: 2.3269}
  mesh: meshes/wall_10.obj
- x: 49.0741
  thickness: 0.3
  appearance: {shade: 0.2431, texture_seed: 1450659942}
  passage: {shape: sphere, y: -0.1038, z: 2.5074, size: 1.2806}
  mesh: meshes/wall_11.obj
- x: 54.4609
  thickness: 0.3
  appearance: {shade: 0.7266, texture_seed: 894798659}
  passage: {shape: sphere, y: 0.9017, z: 1.275, size: 1.381}
  mesh: meshes/wall_12.obj
- x: 58.2112
  thickness: 0.3
  appearance: {shade: 0.2966, texture_seed: 1059351330}
  passage: {shape: sphere, y: -0.0254, z: 2.0552, size: 1.7592}
  mesh: meshes/wall_13.obj
