# Tests of the csm executable: exit statuses, messages, check round trips, and MPI runs.
set(csm_bin $<TARGET_FILE:csm>)
set(scenes ${PROJECT_SOURCE_DIR}/config/scenes)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

# csm_cli_test(NAME STATUS n COMMAND arg... [STDOUT re] [STDERR re] [STDOUT_FORBID re]
#              [STDERR_FORBID re]): runs COMMAND through RunCsm.cmake.
function(csm_cli_test name)
  cmake_parse_arguments(T "" "STATUS;STDOUT;STDERR;STDOUT_FORBID;STDERR_FORBID" "COMMAND" ${ARGN})
  string(REPLACE ";" "|" command "${T_COMMAND}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT_STATUS=${T_STATUS}
                   "-DSTDOUT_MATCH=${T_STDOUT}" "-DSTDERR_MATCH=${T_STDERR}"
                   "-DSTDOUT_FORBID=${T_STDOUT_FORBID}" "-DSTDERR_FORBID=${T_STDERR_FORBID}"
                   -P ${here}/RunCsm.cmake)
endfunction()

foreach(scene fbs02-compression fbs02-extension smoke)
  add_test(NAME cli.check_round_trip.${scene}
           COMMAND ${CMAKE_COMMAND} -DCSM=${csm_bin} -DSCENE=${scenes}/${scene}.yaml
                   -DWORK=${work} -P ${here}/CheckRoundTrip.cmake)
endforeach()

# Malformed scenes: exit 2 with one line naming the file, the line and the key.
csm_cli_test(check_unknown_key STATUS 2 COMMAND ${csm_bin} check ${here}/malformed/unknown-key.yaml
             STDERR "^csm check: [^\n]*unknown-key.yaml:5: contact.fricton: unknown key[^\n]*\n$")
csm_cli_test(check_out_of_range STATUS 2 COMMAND ${csm_bin} check ${here}/malformed/out-of-range.yaml
             STDERR "out-of-range.yaml:5: contact.friction: must be in \\[0, 10\\], got 12")
csm_cli_test(check_wrong_type STATUS 2 COMMAND ${csm_bin} check ${here}/malformed/wrong-type.yaml
             STDERR "wrong-type.yaml:5: grains.count: expected an integer")
csm_cli_test(check_missing_required STATUS 2
             COMMAND ${csm_bin} check ${here}/malformed/missing-required.yaml
             STDERR "missing-required.yaml:[0-9]+: loading.confining_pressure: is required")
csm_cli_test(check_unreadable_scene STATUS 2 COMMAND ${csm_bin} check ${here}/no-such-scene.yaml
             STDERR "no-such-scene.yaml: cannot read the scene file")

# --set overrides, valid and not.
csm_cli_test(check_set_valid STATUS 0
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set contact.friction=0.25
                     --set localisation.element=[0,1]
             STDOUT "friction: 0.25\n.*" STDERR "^$")
csm_cli_test(check_set_out_of_range STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set contact.friction=12
             STDERR "--set contact.friction=12: contact.friction: must be in")
csm_cli_test(check_set_unknown_key STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set contact.frction=0.3
             STDERR "contact.frction: unknown key; did you mean contact.friction")

# The command line itself.
csm_cli_test(unknown_subcommand STATUS 2 COMMAND ${csm_bin} frobnicate
             STDERR "unknown subcommand 'frobnicate'; the subcommands are run, check, prepare, ve")
csm_cli_test(unknown_option STATUS 2 COMMAND ${csm_bin} check ${scenes}/smoke.yaml --frobnicate
             STDERR "frobnicate")
csm_cli_test(no_subcommand STATUS 2 COMMAND ${csm_bin} STDERR "subcommand")
csm_cli_test(help STATUS 0 COMMAND ${csm_bin} --help
             STDOUT "cross-scale FEM x DEM.*run.*check.*prepare.*ve.*Example:.*csm check")
csm_cli_test(version STATUS 0 COMMAND ${csm_bin} --version
             STDOUT "^csm ${PROJECT_VERSION} \\(git [^)]+\\)\nPETSc [0-9]+\\.[0-9]+\\.[0-9]+\nHDF5 [0-9]+\\.[0-9]+\\.[0-9]+[^\n]*\nMPI [^\n]+")

# run, prepare and ve: inputs validated (exit 2) before anything is computed or written.
csm_cli_test(run_bad_scene STATUS 2 COMMAND ${csm_bin} run ${here}/malformed/out-of-range.yaml
             STDERR "contact.friction")
csm_cli_test(run_refuses_to_overwrite STATUS 2
             COMMAND ${csm_bin} run ${scenes}/smoke.yaml --out ${here}/data/finished-run
             STDERR "curve.csv exists already and would be overwritten")
csm_cli_test(run_unreadable_restart STATUS 2
             COMMAND ${csm_bin} run ${scenes}/smoke.yaml --restart ${work}/none.h5
             STDERR "cannot read checkpoint")
csm_cli_test(prepare_needs_out STATUS 2 COMMAND ${csm_bin} prepare ${scenes}/smoke.yaml
             STDERR "--out")
csm_cli_test(prepare_refuses_to_overwrite STATUS 2
             COMMAND ${csm_bin} prepare ${scenes}/smoke.yaml --out ${here}/data/path.csv
             STDERR "^csm prepare: [^\n]*path.csv exists already and would be overwritten")
csm_cli_test(prepare_missing_folder STATUS 2
             COMMAND ${csm_bin} prepare ${scenes}/smoke.yaml --out ${work}/no-such-folder/ve.h5
             STDERR "the folder of --out [^\n]*no-such-folder/ve.h5' does not exist")
csm_cli_test(ve_needs_path STATUS 2 COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --out ${work}/ve
             STDERR "--path")
csm_cli_test(ve_one_source STATUS 2
             COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --path ${here}/data/path.csv
                     --out ${work}/ve --ve ${here}/data/path.csv --packing ${here}/data/path.csv
             STDERR "excludes")
csm_cli_test(ve_refuses_to_overwrite STATUS 2
             COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --path ${here}/data/path.csv
                     --out ${here}/data/finished-ve
             STDERR "ve.csv exists already and would be overwritten")
csm_cli_test(ve_path_wrong_header STATUS 2
             COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --path ${here}/data/path-wrong-header.csv
                     --out ${work}/ve-bad-path
             STDERR "^csm ve: [^\n]*header.csv:1: column 3 must be F21 or s21, got 'G21'\n$")
csm_cli_test(ve_path_not_a_number STATUS 2
             COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --path ${here}/data/path-not-a-number.csv
                     --out ${work}/ve-bad-path
             STDERR "^csm ve: [^\n]*number.csv:3: 'zero' is not a finite number\n$")
csm_cli_test(ve_not_a_prepared_file STATUS 2
             COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --path ${here}/data/path.csv
                     --out ${work}/ve-bad-file --ve ${here}/data/path.csv
             STDERR "^csm ve: --ve '[^\n]*path.csv': [^\n]*not an HDF5 file")
csm_cli_test(ve_packing_malformed STATUS 2
             COMMAND ${csm_bin} ve ${scenes}/smoke.yaml --path ${here}/data/path.csv
                     --out ${work}/ve-bad-packing --packing ${here}/data/path.csv
             STDERR "^csm ve: [^\n]*path.csv:1: the first line must be '# cell H11,H12,H21,H22'")

# prepare and ve computing: outputs checked against independent numbers (ve_cases.py).
string(REPLACE ";" " " mpiexec "${CSM_MPIEXEC}")
foreach(case prepare_layout prepare_mpi2 prepare_distinct_seeds drained_biaxial
             ve_from_prepared ve_at_confinement packing_lattice not_converged tangent_csv)
  add_test(NAME cli.${case}
           COMMAND ${CSM_PYTHON} ${here}/ve_cases.py ${case} --csm ${csm_bin}
                   --scene ${scenes}/smoke.yaml --mpiexec ${mpiexec})
endforeach()

# The paper's scene and its rupture rule on one VE (a few seconds of DEM).
add_test(NAME cli.paper_ve_rupture_rule
         COMMAND ${CSM_PYTHON} ${here}/ve_cases.py paper_ve_rupture_rule --csm ${csm_bin}
                 --scene ${scenes}/fbs02-compression.yaml --mpiexec ${mpiexec})

# Under MPI: every rank parses and validates, only rank 0 prints, all ranks agree on the status.
csm_cli_test(mpi2_check_smoke STATUS 0
             COMMAND ${CSM_MPIEXEC} -np 2 ${csm_bin} check ${scenes}/smoke.yaml
             STDOUT "^name: \"smoke\"\n" STDOUT_FORBID "specimen:.*specimen:")
csm_cli_test(mpi2_check_malformed STATUS 2
             COMMAND ${CSM_MPIEXEC} -np 2 ${csm_bin} check ${here}/malformed/unknown-key.yaml
             STDERR "contact.fricton" STDERR_FORBID "fricton.*fricton")

# The explicit scheme's keys (docs/explicit.md): a negative rate, a missing or doubled rate, a key
# the scheme cannot use, keys of the other scheme, a damping out of range, a time step over the
# mesh's limit.
set(explicit_run --set solver.scheme=explicit --set loading.inertial_number=1e-3)
csm_cli_test(explicit_negative_rate STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set solver.scheme=explicit
                     --set loading.axial_strain_rate=-5
             STDERR "loading.axial_strain_rate: must be")
csm_cli_test(explicit_needs_a_rate STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set solver.scheme=explicit
             STDERR "solver.scheme: the explicit scheme needs the platen's rate")
csm_cli_test(explicit_one_rate STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set loading.axial_strain_rate=400
             STDERR "loading.axial_strain_rate: give the platen's rate once")
csm_cli_test(explicit_no_rupture_passes STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.max_rupture_passes=5
             STDERR "solver.max_rupture_passes: cannot be used with solver.scheme explicit")
csm_cli_test(explicit_no_path_following STATUS 2
             COMMAND ${csm_bin} check ${scenes}/fbs02-compression.yaml ${explicit_run}
                     --set solver.max_rupture_passes=0
             STDERR "path.control: cannot be used with solver.scheme explicit")
csm_cli_test(implicit_no_rate STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set loading.inertial_number=1e-3
             STDERR "loading.inertial_number: cannot be used with solver.scheme implicit")
csm_cli_test(explicit_safety_over_one STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.time_step_safety=1.5
             STDERR "solver.time_step_safety: must be in")
csm_cli_test(explicit_damping_below_one STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.local_damping=1
             STDERR "solver.local_damping: must be in")
csm_cli_test(implicit_no_mesh_damping STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set solver.local_damping=0.5
             STDERR "solver.local_damping: cannot be used with solver.scheme implicit")
csm_cli_test(explicit_mesh_mass_positive STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.mesh_mass_scale=0
             STDERR "solver.mesh_mass_scale: must be > 0, got 0")
csm_cli_test(implicit_no_mesh_mass_scale STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set solver.mesh_mass_scale=0.25
             STDERR "solver.mesh_mass_scale: cannot be used with solver.scheme implicit")
csm_cli_test(implicit_no_settled_rows STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml --set solver.settle_rows=true
             STDERR "solver.settle_rows: cannot be used with solver.scheme implicit")
csm_cli_test(explicit_settle_window_needs_settled_rows STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.settle_window=100
             STDERR "solver.settle_window: is read only with solver.settle_rows true")
csm_cli_test(explicit_settled_rows_ramp_within_each_row STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.settle_rows=true --set loading.rate_ramp_strain=2e-4
             STDERR "loading.rate_ramp_strain: cannot be used with solver.settle_rows")
csm_cli_test(explicit_settle_cap_below_its_window STATUS 2
             COMMAND ${csm_bin} check ${scenes}/smoke.yaml ${explicit_run}
                     --set solver.settle_rows=true --set solver.settle_max_steps=100
             STDERR "solver.settle_max_steps: solver.settle_max_steps \\(100\\) must not be below")
csm_cli_test(explicit_time_step_over_the_limit STATUS 2
             COMMAND ${csm_bin} run ${scenes}/smoke.yaml --out ${work}/explicit_dt ${explicit_run}
                     --set solver.time_step=1e-3
             STDERR "solver.time_step = .* is above the stable limit")
add_test(NAME cli.explicit_dt_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${work}/explicit_dt)
set_tests_properties(cli.explicit_dt_clean PROPERTIES FIXTURES_SETUP explicit_dt)
set_tests_properties(cli.explicit_time_step_over_the_limit PROPERTIES FIXTURES_REQUIRED explicit_dt)
