format_version: 1
name: level_129
seed: 5000
corridor: {length: 40.0204, width: 6.0, height: 4.0, shade: 0.5438}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 38.0204
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.2947, texture_seed: 933941143}
  passage: {shape: sphere, y: 0.4576, z: 1.9119, size: 1.3695}
  mesh: meshes/wall_00.obj
- x: 6.6406
  thickness: 0.3
  appearance: {shade: 0.7479, texture_seed: 88732644}
  passage: {shape: cube, y: 0.9576, z: 1.732, size: 2.3481}
  mesh: meshes/wall_01.obj
- x: 11.2488
  thickness: 0.3
  appearance: {shade: 0.1073, texture_seed: 682521629}
  passage: {shape: sphere, y: 0.3723, z: 2.7472, size: 2.0817}
  mesh: meshes/wall_02.obj
- x: 14.5282
  thickness: 0.3
  appearance: {shade: 0.6471, texture_seed: 1627962896}
  passage: {shape: cube, y: 1.0808, z: 2.5765, size: 1.5428}
  mesh: meshes/wall_03.obj
- x: 19.1066
  thickness: 0.3
  appearance: {shade: 0.2738, texture_seed: 1810575102}
  passage: {shape: cube, y: -0.3135, z: 2.5136, size: 1.9946}
  mesh: meshes/wall_04.obj
- x: 23.5431
  thickness: 0.3
  appearance: {shade: 0.8297, texture_seed: 1915405585}
  passage: {shape: sphere, y: -0.9815, z: 1.4163, size: 1.1319}
  mesh: meshes/wall_05.obj
- x: 28.6384
  thickness: 0.3
  appearance: {shade: 0.1103, texture_seed: 150268017}
  passage: {shape: sphere, y: -0.0945, z: 2.631, size: 1.9166}
  mesh: meshes/wall_06.obj
- x: 34.2129
  thickness: 0.3
  appearance: {shade: 0.7205, texture_seed: 1180012758}
  passage: {shape: cube, y: -1.0985, z: 1.6271, size: 1.5588}
  mesh: meshes/wall_07.obj
- x: 37.4704
  thickness: 0.3
  appearance: {shade: 0.1859, texture_seed: 1091622299}
  passage: {shape: sphere, y: -1.2464, z: 1.7562, size: 2.2836}
  mesh: meshes/wall_08.obj
