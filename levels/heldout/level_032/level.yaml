format_version: 1
name: level_032
seed: 4000
corridor: {length: 32.4534, width: 6.0, height: 4.0, shade: 0.639}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 30.4534
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.6209, texture_seed: 1502097816}
  passage: {shape: cube, y: -0.8205, z: 1.3807, size: 2.34}
  mesh: meshes/wall_00.obj
- x: 6.7557
  thickness: 0.3
  appearance: {shade: 0.3577, texture_seed: 10530186}
  passage: {shape: cube, y: -0.0182, z: 1.6793, size: 1.7024}
  mesh: meshes/wall_01.obj
- x: 9.899
  thickness: 0.3
  appearance: {shade: 0.8963, texture_seed: 1553315275}
  passage: {shape: cube, y: -0.0241, z: 1.3964, size: 1.9625}
  mesh: meshes/wall_02.obj
- x: 13.0995
  thickness: 0.3
  appearance: {shade: 0.1147, texture_seed: 386805984}
  passage: {shape: sphere, y: 0.9778, z: 1.7205, size: 1.614}
  mesh: meshes/wall_03.obj
- x: 18.0933
  thickness: 0.3
  appearance: {shade: 0.7216, texture_seed: 1263231917}
  passage: {shape: sphere, y: 0.6221, z: 1.9117, size: 1.9108}
  mesh: meshes/wall_04.obj
- x: 21.6525
  thickness: 0.3
  appearance: {shade: 0.3494, texture_seed: 790277593}
  passage: {shape: cube, y: -0.2704, z: 2.009, size: 1.9057}
  mesh: meshes/wall_05.obj
- x: 26.2604
  thickness: 0.3
  appearance: {shade: 0.6117, texture_seed: 1291881520}
  passage: {shape: sphere, y: -0.219, z: 2.0626, size: 1.8064}
  mesh: meshes/wall_06.obj
- x: 29.9034
  thickness: 0.3
  appearance: {shade: 0.25, texture_seed: 594342116}
  passage: {shape: sphere, y: -0.385, z: 2.3014, size: 1.9428}
  mesh: meshes/wall_07.obj
