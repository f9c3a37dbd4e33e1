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

tangent:
  kind: numerical       # the contact tangent is about twice too stiff: Newton then converges
                        # only linearly (rate ~0.5) and needs more than 15 iterations

solver:
  initial_increment: 1.0e-3
  max_increment: 1.0e-3  # exactly four steps

output:
  fields_every: 1
  vtk: true

checkpoint:
  every: 2               # a checkpoint mid-run, so restart can be tested on it
