# The hostile-input campaign's base scene: one Q8 element (4 Gauss points), 20-grain VEs, two
# load steps to 0.2 %; every valid variant of a checkpoint, cache or path finishes in seconds.
name: tiny
specimen:
  width: 0.0055
  height: 0.0055
  nx: 1
  ny: 1
loading:
  test: compression
  confining_pressure: 7.0e6
  final_axial_strain: 0.002
grains:
  count: 20
  seed: 1
dem:
  max_steps: 3000
tangent:
  kind: contact
solver:
  initial_increment: 1.0e-3
  max_increment: 1.0e-3
  max_rupture_passes: 0
  max_iterations: 15
output:
  fields_every: 1
  vtk: false
checkpoint:
  every: 1
