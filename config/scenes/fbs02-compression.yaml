# The paper's biaxial compression of Fontainebleau sandstone (plane strain, sigma3 = 7 MPa):
# an 11 mm x 22 mm specimen meshed with 5 x 10 Q8 elements, a 400-grain bonded VE at each of the
# 200 Gauss points, Table 1 of the paper in the normalisation of DESIGN.md. Every key is listed in
# docs/scene-reference.md; keys left out here take their defaults.
name: fbs02-compression

specimen:
  width: 0.011          # m, the tested cores are 11 mm wide ...
  height: 0.022         # m, ... and 22 mm high
  nx: 5
  ny: 10

loading:
  test: compression
  confining_pressure: 7.0e6   # Pa, sigma3
  final_axial_strain: 0.07    # the paper follows the band to 7 %
  platen: smooth

localisation:
  # One weaker element at the left edge near mid-height lets the band choose its place
  # without imposing its direction.
  trigger: weak_element
  element: [0, 4]
  bond_strength_factor: 0.8

grains:
  count: 400
  mean_radius: 1.3e-4   # m: d50 ~ 0.26 mm for Fontainebleau sandstone
  radius_spread: 0.2    # well sorted
  density: 2650         # quartz
  seed: 1

preparation:
  pressure: 7.0e6             # sigma0 = sigma3: the specimen starts in equilibrium
  target_coordination: 3.05   # the paper's dense packing
  coordination_tolerance: 0.1
  compaction_friction: 0.35   # gives Z ~ 3.04 at 7 MPa in the pre-study (reference/notes.md)
  adjust_friction: true

contact:                # Table 1, dimensionless (docs/scene-reference.md gives the conversion)
  stiffness_level: 750  # kn / sigma0
  stiffness_ratio: 1.0  # kn / kt
  friction: 0.5         # mu
  # Calibrated (docs/VALIDATION.md, Method; jobs/ve-calibration.sh at 2, 7 and 12 MPa). Table 1 as
  # read (fnc = ftc = 6, lr = 0.1 mu <a>) gives VEs whose debonded friction angle is ~16 deg and
  # whose peak the bonds set alone (c = 16 MPa, phi = 5 deg at fnc = ftc = 22). The debonded
  # friction angle grows with the rolling lever: 16, 27, 34, 36, 39 deg at rolling_lever 0.1,
  # 0.5, 1, 2, 4; rolling_lever 2 (lr = <a>, rolling resistance standing in for the angularity
  # disks lack) gives the paper's residual phi = 36 deg. A tensile strength of 3 and a shear
  # strength of 12 then put the VE peaks at 19.2 / 39.6 / 55.0 MPa at 2 / 7 / 12 MPa
  # (c = 3.0 MPa, phi = 39.9 deg; the peak at 2.15 % at 7 MPa, seed 1).
  normal_strength: 3.0  # fnc / (sigma0 <a>)
  shear_strength: 12.0  # ftc / (sigma0 <a>)
  rolling_lever: 2.0    # lr / (mu <a>): Mc = fnc lr, kr = kn lr^2
  rupture_exponent: 2.0 # nf

dem:
  integrator: gear
  time_step_factor: 0.1
  local_damping: 0.7
  inertial_number: 1.0e-3
  # Hold until the stress changes by < 1e-4 over 10 steps and the unbalanced force ratio is
  # < 1e-3: near the peak the macro residual's floor is then 1e-4 of the boundary forces, 10x
  # below the acceptance (1e-3 / 1e-2 leaves it at 1.4e-3, above: the hold row of docs/TRADEOFFS.md).
  stress_tolerance: 1.0e-4
  force_tolerance: 1.0e-3
  # A band VE late in the branch can lose its skeleton: at 6.3 % gp 47, compressed by a further
  # 1e-5, collapses from 7.5 MPa to 17 kPa over 62 000 DEM steps. 20 000 stopped the run there
  # (docs/micro.md, "Driving one evaluation"); a trial of a settled VE ends long before the budget.
  max_steps: 200000
  # Every trial of a step starts from the committed state (DESIGN.md's contract), its bonds
  # held intact; the bonds overloaded at a converged solution break in the rupture passes of
  # solver.max_rupture_passes, and the step is solved again.
  trial_start: committed
  # After the peak a band VE's quasi-static response has folds: past one, it avalanches at a
  # fixed cell (~1900 DEM steps of hold; at step 130, 199 of 200 trials of an increment up to
  # 5e-4 hold for at most 500), and from the committed state the Newton iterates meet it on one
  # side or the other, so no step converges (the run stopped at 2.05 %). In a step whose first
  # attempt failed, a trial that held for more than 50 windows (500 steps) is taken as its
  # step's start, as a rupture is (docs/micro.md, the states of a VolumePoint); curve.csv's avalanches
  # counts them.
  avalanche_windows: 50

tangent:
  # The consistent tangent of the relaxed VE by static condensation: 2-3 Newton iterations per
  # step before the ruptures where the contact operator took 10-20, and the run gets further in
  # equilibrium (the tangent row of docs/TRADEOFFS.md).
  kind: condensed

solver:
  initial_increment: 1.0e-3
  min_increment: 1.0e-6
  max_increment: 2.5e-3
  # A step is accepted in equilibrium only: the out-of-balance force on the free dofs below
  # 1e-3 of the boundary forces (confining pressure and platen reactions, ~7e4 N/m at the
  # start), 25 N/m at the least (above the VEs' noise), AND a correction below 1e-3 of the
  # displacement (macro/README.md, "When a load step is accepted").
  residual_rtol: 1.0e-3
  residual_atol: 25.0
  correction_rtol: 1.0e-3
  acceptance: equilibrium
  line_search: basic
  max_iterations: 30
  # The rupture set of a step is the solver's: after each converged solve every bond with
  # zeta > 1 breaks in all VEs at once and the step is solved again, up to 20 times.
  max_rupture_passes: 20

path:
  # Past the first step a step prescribes the specimen's lateral expansion and the platen
  # displacement is found by the solve, so the run follows the equilibrium branch through the
  # ruptures' snap-backs instead of cascading at a fixed platen (macro/README.md, "Path
  # following"). Increments of lateral strain, grown and cut like the platen's.
  control: lateral
  min_increment: 1.0e-7
  max_increment: 1.0e-3

checkpoint:
  every: 10
