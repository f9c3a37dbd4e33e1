# A tiny biaxial compression for CI and the README's demo: 1 x 2 Q8 elements (8 Gauss points),
# 60-grain VEs, load steps of at most 1e-3 to 0.4 %. It exercises every part of a run (preparation, the farm,
# Newton, checkpoints) and is meant to finish in about a minute on two cores; its numbers mean
# nothing physically.
name: smoke

specimen:
  width: 0.011
  height: 0.022
  nx: 1
  ny: 2

loading:
  test: compression
  confining_pressure: 7.0e6
  final_axial_strain: 0.004

grains:
  count: 60
  seed: 1

dem:
  max_steps: 5000       # small VEs settle fast; a tight budget keeps CI quick
  avalanche_windows: 0  # the tests pin this scene's curve as it was before the defaults moved

tangent:
  kind: numerical       # the contact tangent is about twice too stiff: Newton then converges
                        # only linearly (rate ~0.5) and needs more than 15 iterations

solver:
  initial_increment: 1.0e-3
  max_increment: 1.0e-3  # exactly four steps
  # The settings the scene was built with, before the defaults became the paper scenes': bonds
  # break inside the DEM runs, bt line search, at most 15 iterations, residual floor 20 N/m and
  # no correction test. The tests that run it (tests/run, tests/cli, tests/faults,
  # tests/extremes) compare its curves bit for bit between ranks and restarts.
  max_rupture_passes: 0
  line_search: bt
  max_iterations: 15
  residual_atol: 20.0
  correction_rtol: 0.0

output:
  fields_every: 1
  vtk: true

checkpoint:
  every: 2               # a checkpoint mid-run, so restart can be tested on it
