format_version: 1
name: level_000
seed: 4000
corridor: {length: 17.5863, width: 6.0, height: 4.0, shade: 0.5181}
start:
  x: 0.0
  y: [-0.5, 0.5]
  z: [1.5, 2.5]
exit_x: 15.5863
walls:
- x: 3.6
  thickness: 0.3
  appearance: {shade: 0.139, texture_seed: 1617077156}
  passage: {shape: sphere, y: 1.2237, z: 1.5575, size: 1.9637}
  mesh: meshes/wall_00.obj
- x: 7.1729
  thickness: 0.3
  appearance: {shade: 0.5837, texture_seed: 947999843}
  passage: {shape: cube, y: 0.1222, z: 2.1688, size: 2.3288}
  mesh: meshes/wall_01.obj
- x: 11.0406
  thickness: 0.3
  appearance: {shade: 0.0963, texture_seed: 988874904}
  passage: {shape: sphere, y: 0.8485, z: 1.6868, size: 1.85}
  mesh: meshes/wall_02.obj
- x: 15.0363
  thickness: 0.3
  appearance: {shade: 0.7484, texture_seed: 711776857}
  passage: {shape: cube, y: 1.4029, z: 2.3427, size: 1.9707}
  mesh: meshes/wall_03.obj
