# YADE's FEMxDEM example biaxialSmooth.py (Guo & Zhao; /usr/share/doc/yade/examples/FEMxDEM)
# as close as this schema allows, for the side-by-side run of bench/peers/run_peers.sh
# (docs/PERFORMANCE.md, the YADE row): a 50 mm x 100 mm specimen, 8 x 16
# Q8 elements with 2 x 2 Gauss points (512), a 400-disk periodic VE at each, smooth platens,
# confinement 0.1 MPa, load steps of 1e-3 axial strain, each imposed on the VEs in about 100
# DEM steps without an equilibrium hold, the elastic contact tangent. YADE's RVE
# (prepareRVE.py): radii 5 mm +- 40 %, rho = 2650 (cylinders), Cundall-Strack contacts
# kn = E*2r1r2/(r1+r2) with E = 600 MPa on a 0.1 m thick slab, kt = 0.8 kn, compacted
# frictionless to 0.1 MPa, then friction angle 0.5 rad; Newton damping 0.1.
# Not representable here: YADE's kn grows with the radii (here one kn, its mean-pair value) and
# YADE has no bonds (here every bond of the preparation is ~1e-6 of the contact forces and breaks
# at the first tangential load). YADE's Newton stops on |du|/|u| < 1e-2 of the load step's u
# alone: so does this scene (solver.acceptance: correction, correction_reference: step, residual
# tests out of reach).
# The loose dem tests below also end this scene's own preparation early; run_peers.sh
# therefore prepares the VE with tight ones (csm prepare --set dem.hold_window=10 --set
# dem.stress_tolerance=1e-4 --set dem.force_tolerance=1e-3) and passes it as
# preparation.cache. Every key is in docs/scene-reference.md.
name: yade-biaxial

specimen:
  width: 0.05           # m, lx
  height: 0.1           # m, ly
  nx: 8
  ny: 16

loading:
  test: compression
  confining_pressure: 1.0e5   # Pa, YADE's confining = -1e5
  final_axial_strain: 0.003   # 3 load steps; YADE's example runs 100
  platen: smooth              # YADE: both platens free to slide, bottom centre node pinned

grains:
  count: 400
  mean_radius: 5.0e-3   # m, rMean
  radius_spread: 0.4    # rRelFuzz
  density: 2650
  seed: 1               # one packing for every Gauss point, as YADE's 0.yade.gz

preparation:
  pressure: 1.0e5            # YADE's PeriTriaxController goal
  compaction_friction: 0.0   # frictionAngle = 0 while compacting
  adjust_friction: false

contact:
  stiffness_level: 300       # kn/sigma0 = E<a>/(0.1 m * 0.1 MPa) = 600e6 * 5e-3 / 1e4
  stiffness_ratio: 1.25      # kn/kt = 1/poisson, poisson = 0.8
  friction: 0.546            # tan(0.5 rad), setContactFriction(0.5)
  normal_strength: 1.0e-6    # cohesionless: the schema needs a bond strength > 0
  shear_strength: 1.0e-6
  rolling_lever: 0.0         # Cundall-Strack: no rolling resistance

dem:
  integrator: gear           # dynamics with Cundall's local damping, as YADE's NewtonIntegrator
  # dt = 1.0e-5 s. YADE's PWaveTimeStep is 3.16e-5 s = 0.63 sqrt(m_min/kn), beyond Gear's
  # stability bound (0.247 at kt = 0.8 kn, refused): 0.2 is as close as Gear allows.
  time_step_factor: 0.2
  local_damping: 0.1         # NewtonIntegrator(damping=.1)
  # YADE imposes an increment de in 1e5*max|de| DEM steps (100 at 1e-3). Here the ramp has
  # |dF - I| / (I sqrt(sigma/rho)/<a> dt) steps: I = 8.5e-4 gives ~100 steps at |dF - I| = 1e-3
  # and sigma = 0.1 MPa, i.e. the same steps per increment as YADE, 3.2x less simulated time.
  inertial_number: 8.5e-4
  min_steps_per_increment: 2 # YADE's max(..., 2)
  hold_window: 1             # no hold to speak of: YADE reads the stress right after the ramp;
  stress_tolerance: 0.5      # these loose tests pass one step after it
  force_tolerance: 0.5
  max_steps: 20000
  avalanche_windows: 0       # YADE has no such rule

tangent:
  kind: contact              # YADE's getStressAndTangent: the elastic contact stiffness

solver:
  initial_increment: 1.0e-3  # vel / ly = 1e-4 / 0.1 per load step
  min_increment: 1.0e-6
  max_increment: 1.0e-3
  max_iterations: 100        # prob.solve(iter_max=100)
  correction_rtol: 1.0e-2    # MultiScale(rtol=1e-2) on |du|/|u|, u the load step's displacement
  correction_reference: step
  acceptance: correction     # on the correction alone: curve.csv says which rows are not in
                             # equilibrium
  residual_rtol: 1.0e-12     # YADE tests no force residual
  residual_atol: 1.0e-9
  line_search: basic        # YADE takes full Newton steps
  max_rupture_passes: 0      # YADE's bonds (none here) break inside the DEM runs

output:
  fields_every: 1            # YADE writes Gauss-point files and a VTK file every step
  vtk: true
