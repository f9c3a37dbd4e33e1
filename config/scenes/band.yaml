# A small biaxial compression in which a shear band forms (issues 5 and 6): 2 x 4 Q8 elements
# (32 Gauss points), 80-grain VEs with Table 1 as written, sigma3 = 7 MPa, one weaker element at
# the left edge in the second row. q peaks at 11.7 MPa at 0.70 % and drops to 9.3 MPa (-20 %) at
# 0.90 %, where the run stops, with the strain in a band at about 44 degrees rising from the weak
# element to the right face; about 40 s on two cores. Why it stops there, and what was tried
# to go further into the softening: docs/band-scene.md.
name: band

specimen:
  width: 0.011
  height: 0.022
  nx: 2
  ny: 4

loading:
  test: compression
  confining_pressure: 7.0e6
  final_axial_strain: 0.009   # Newton stalls at 0.97 % (docs/band-scene.md)

localisation:
  trigger: weak_element
  element: [0, 1]             # left edge, second row of four
  bond_strength_factor: 0.8

grains:
  count: 80                   # 150 grains (seed 1) stalled at 0.86 %, twice the cost
  seed: 2                     # seed 1 hardens again after a first drop (docs/band-scene.md)

dem:
  integrator: gear            # FIRE (seed 1) stalled at the first peak, 0.45 %
  max_steps: 5000
  trial_start: committed      # every Newton iterate from the committed state (the contract)
  avalanche_windows: 0        # as the scene was built; tests/band and the tutorial pin its curve

tangent:
  # The consistent VE tangent: 1 Newton iteration per step before the first ruptures, no extra
  # DEM run (the forward-difference tangent it replaced needed a perturbation of 1e-4 here).
  kind: condensed

solver:
  line_search: basic          # bt stagnates at the onset of bond breakage (DIVERGED_LINE_SEARCH)
  initial_increment: 5.0e-4
  max_increment: 5.0e-4
  max_iterations: 20
  easy_iterations: 6
  residual_atol: 400          # N/m: one bond rupture in an 80-grain VE moves a nodal force by
                              # a few hundred N/m, so tighter tolerances chase rupture noise;
                              # 400 N/m is 2.4e-3 of the boundary forces at most here (not a
                              # paper scene: ctest band.in_equilibrium checks every row)
  predictor: axial            # the settings below were chosen with it (docs/band-scene.md); the
                              # secant predictor takes 49 steps instead of 37 here (113 s vs 65 s)
  # The rupture set of a step is the solver's: bonds held during the iterations, then broken
  # where zeta > 1 and the step solved again (18 steps to 0.9 %, up to 17 passes a step).
  max_rupture_passes: 20
  correction_rtol: 0.0         # the residual test alone (tests/band pins the curve)

output:
  fields_every: 1
  vtk: true

checkpoint:
  every: 5                    # step 15, after the peak (step 14), is where the restart test starts
