# Base scene of the speed-accuracy study (jobs/tradeoffs.sh, docs/TRADEOFFS.md): the FBS02
# material and numerics of fbs02-compression.yaml on a reduced specimen, 2 x 4 Q8 elements
# (32 Gauss points) with 100-grain VEs, compressed to 3 % axial strain. The grains (but their
# count), preparation, contact, dem, tangent and solver sections are copies of
# fbs02-compression.yaml at commit ae35935 (its calibration; the reasons are in its comments).
# The study changes one key at a time from here with --set, so this file must follow that
# scene whenever its calibration changes, and jobs/tradeoffs.sh's matrix with it.
name: tradeoffs

specimen:
  width: 0.011
  height: 0.022
  nx: 2
  ny: 4

loading:
  test: compression
  confining_pressure: 7.0e6
  final_axial_strain: 0.03    # past the peak and into the softening, at a fraction of 7 %'s cost
  platen: smooth

localisation:
  trigger: weak_element
  element: [0, 1]             # left edge, second row of four: just below mid-height
  bond_strength_factor: 0.8

grains:
  count: 100                  # the study's base VE; 50-400 are variants
  mean_radius: 1.3e-4
  radius_spread: 0.2
  density: 2650
  seed: 1

preparation:
  pressure: 7.0e6
  target_coordination: 3.05
  coordination_tolerance: 0.1
  compaction_friction: 0.35
  adjust_friction: true

contact:
  stiffness_level: 750
  stiffness_ratio: 1.0
  friction: 0.5
  normal_strength: 22.0       # the first FBS02 calibration (the study was made with it)
  shear_strength: 22.0
  rolling_lever: 0.1
  rupture_exponent: 2.0

dem:
  integrator: gear
  time_step_factor: 0.1
  local_damping: 0.7
  inertial_number: 1.0e-3
  stress_tolerance: 1.0e-3
  force_tolerance: 1.0e-2
  max_steps: 20000
  trial_start: last_trial
  avalanche_windows: 0

tangent:
  kind: contact
  scheme: forward
  perturbation: 1.0e-5

solver:
  initial_increment: 1.0e-3
  min_increment: 1.0e-6
  max_increment: 2.5e-3
  residual_rtol: 1.0e-3       # the acceptance of fbs02-compression.yaml since issue 16: in
  residual_atol: 25.0         # equilibrium only (the study of docs/TRADEOFFS.md was made with
  correction_rtol: 1.0e-3     # atol 100 N/m OR a correction below 1e-3)
  acceptance: equilibrium
  line_search: basic
  max_iterations: 30
  max_rupture_passes: 0       # bonds break inside the DEM runs, as when the study was made

output:
  fields_every: 1             # the band angle is read from the last step of fields.h5
  vtk: false

checkpoint:
  every: 0                    # only when a run stops: the study compares curves, not restarts
