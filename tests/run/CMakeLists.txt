# Whole runs of the smoke scene with DEM material points: rank-count independence (1, 2, 3
# ranks give the same curve bit for bit), restart equivalence (on the same and on another rank
# count, and after a SIGKILL), all through the csm executable.
set(smoke ${PROJECT_SOURCE_DIR}/config/scenes/smoke.yaml)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(csm $<TARGET_FILE:csm>)
set(same ${CMAKE_CURRENT_SOURCE_DIR}/same_curve.sh)

# smoke_run(NAME DIR NP SETTINGS...): the smoke scene with SETTINGS on NP ranks into ${out}/DIR,
# emptied first, as the test and fixture run.NAME / NAME.
function(smoke_run name dir np)
  add_test(NAME run.${name}
           COMMAND ${CMAKE_COMMAND} -E env ${CSM_MPIEXEC} -np ${np} ${csm} run ${smoke}
                   --out ${out}/${dir} ${ARGN})
  set_tests_properties(run.${name} PROPERTIES FIXTURES_SETUP ${name} TIMEOUT 300 PROCESSORS 2)
  add_test(NAME run.${name}_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/${dir})
  set_tests_properties(run.${name}_clean PROPERTIES FIXTURES_SETUP ${name})
  set_tests_properties(run.${name} PROPERTIES DEPENDS run.${name}_clean)
endfunction()

foreach(np 1 2 3)
  smoke_run(smoke_np${np} np${np} ${np})
endforeach()

add_test(NAME run.ranks_1_2_identical COMMAND ${same} ${out}/np1/curve.csv ${out}/np2/curve.csv)
add_test(NAME run.ranks_1_3_identical COMMAND ${same} ${out}/np1/curve.csv ${out}/np3/curve.csv)
set_tests_properties(run.ranks_1_2_identical PROPERTIES FIXTURES_REQUIRED "smoke_np1;smoke_np2")
set_tests_properties(run.ranks_1_3_identical PROPERTIES FIXTURES_REQUIRED "smoke_np1;smoke_np3")

# Restart from the step-2 checkpoint of the 2-rank run, on 3 ranks and on 1, in fresh folders.
foreach(np 1 3)
  add_test(NAME run.restart_np2_to_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restarted_run.sh ${CSM_MPIEXEC} -- ${np} ${csm} ${smoke}
                   ${out}/restart${np} ${out}/np2/checkpoint_0002.h5 ${out}/np2/curve.csv)
  set_tests_properties(run.restart_np2_to_np${np} PROPERTIES FIXTURES_REQUIRED smoke_np2
                       TIMEOUT 300 PROCESSORS 2)
endforeach()

add_test(NAME run.sigkill_then_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/killed_run.sh ${CSM_MPIEXEC} -- ${csm} ${smoke}
                 ${out}/killed ${out}/np1/curve.csv)
set_tests_properties(run.sigkill_then_restart PROPERTIES FIXTURES_REQUIRED smoke_np1 TIMEOUT 300
                     PROCESSORS 2)

# rank_variant(NAME CHECKPOINT SETTINGS...): the smoke scene with SETTINGS (--set ...) on 1, 2
# and 3 ranks into NAME_np1..3 (fixtures of the same names), the 2- and 3-rank curves against
# the 1-rank one, and restarts of the 2-rank run from its CHECKPOINT on 1 and on 3 ranks.
function(rank_variant name checkpoint)
  foreach(np 1 2 3)
    smoke_run(${name}_np${np} ${name}_np${np} ${np} ${ARGN})
  endforeach()
  foreach(np 2 3)
    add_test(NAME run.${name}_ranks_1_${np}_identical
             COMMAND ${same} ${out}/${name}_np1/curve.csv ${out}/${name}_np${np}/curve.csv)
    set_tests_properties(run.${name}_ranks_1_${np}_identical PROPERTIES
                         FIXTURES_REQUIRED "${name}_np1;${name}_np${np}")
  endforeach()
  foreach(np 1 3)
    add_test(NAME run.${name}_restart_np2_to_np${np}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restarted_run.sh ${CSM_MPIEXEC} -- ${np} ${csm}
                     ${smoke} ${out}/${name}_restart${np} ${out}/${name}_np2/${checkpoint}
                     ${out}/${name}_np2/curve.csv ${ARGN})
    set_tests_properties(run.${name}_restart_np2_to_np${np} PROPERTIES
                         FIXTURES_REQUIRED ${name}_np2 TIMEOUT 300 PROCESSORS 2)
  endforeach()
endfunction()

# The paper scenes' solver: the condensed tangent, trials from the committed state with the
# rupture passes, and path following by the lateral expansion, to 0.8 % (two snap-backs of the
# smoke VEs). The variants below add one mechanism each to these settings.
set(paper_solver --set tangent.kind=condensed --set dem.trial_start=committed
                 --set solver.max_rupture_passes=10 --set path.control=lateral
                 --set loading.final_axial_strain=0.008 --set checkpoint.every=3)
rank_variant(paper_solver checkpoint_0003.h5 ${paper_solver})

# The paper solver with avalanches taken as their step's start (dem.avalanche_windows), which
# only the attempts after a failed one may do: with 2 Newton iterations an attempt, step 6's
# first attempt fails and is tried again at the same increment, where at 5 windows 32 smoke VE
# trials count as avalanches, so the permission, the retry, the step starts, their end at
# commit and the restart from step 3 are all exercised.
rank_variant(avalanche checkpoint_0003.h5 ${paper_solver}
             --set dem.avalanche_windows=5 --set solver.max_iterations=2)
add_test(NAME run.avalanche_retry_at_step_6
         COMMAND grep -q "^step 6  increment 1.0000e-03 failed, trying it again with avalanches"
                 ${out}/avalanche_np2/log.txt)
set_tests_properties(run.avalanche_retry_at_step_6 PROPERTIES FIXTURES_REQUIRED avalanche_np2)

# Where no trial of the failed attempt held past the windows (a million of them), allowing
# avalanches changes no answer and the retry would be the attempt again bit for bit: the
# increment is cut at once, so the run is the one without avalanches, DEM work included.
foreach(windows 0 1000000)
  smoke_run(avalanche_windows_${windows} avalanche_windows_${windows} 1 ${paper_solver}
            --set dem.avalanche_windows=${windows} --set solver.max_iterations=2)
endforeach()
add_test(NAME run.avalanche_without_long_holds_cuts_at_once
         COMMAND ${same} ${out}/avalanche_windows_0/curve.csv
                 ${out}/avalanche_windows_1000000/curve.csv)
set_tests_properties(run.avalanche_without_long_holds_cuts_at_once PROPERTIES
                     FIXTURES_REQUIRED "avalanche_windows_0;avalanche_windows_1000000")

# The paper solver with the rupture overshoot cut (solver.rupture_overshoot): on the smoke VEs
# at delta 0.2 the first attempts of steps 4, 7, 9 and 10 are cut because a held bond went past
# 1.2 of its strength, so the restarts from step 3 replay cuts, and the 2- and 3-rank runs carry
# each trial's largest rupture index through the farm's response records.
rank_variant(overshoot checkpoint_0003.h5 ${paper_solver} --set solver.rupture_overshoot=0.2)
add_test(NAME run.overshoot_cut_after_the_checkpoint
         COMMAND grep -q "^step 7  increment .* failed, cutting back: RUPTURE_OVERSHOOT"
                 ${out}/overshoot_np2/log.txt)
set_tests_properties(run.overshoot_cut_after_the_checkpoint PROPERTIES
                     FIXTURES_REQUIRED overshoot_np2)

# The implicit VE increment (dem.solver auto: the implicit increment, and dynamic relaxation
# where it does not converge; condensed tangent): the implicit solves, their kept KLU pivots and
# the fallbacks are deterministic functions of a gp's committed state and its trials.
rank_variant(implicit checkpoint_0002.h5 --set dem.solver=auto --set tangent.kind=condensed)

# The independent check of the acceptance test: tools/check_equilibrium recomputes every step's
# residual ratio of the 2-rank run from its fields.h5 (no C++ involved) and requires curve.csv's
# to agree within 1e-8 and every row to meet the smoke scene's tolerance (residual_rtol 1e-3,
# residual_atol 20 N/m, the defaults).
add_test(NAME run.smoke_np2_in_equilibrium
         COMMAND ${CSM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_equilibrium ${out}/np2
                 --rtol 1e-3 --atol 20 --out ${out}/np2_check)
set_tests_properties(run.smoke_np2_in_equilibrium PROPERTIES FIXTURES_REQUIRED smoke_np2
                     TIMEOUT 120)

# A checkpoint of an older csm (no equilibrium columns in its curve) still loads.
add_test(NAME run.restart_from_an_older_checkpoint
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/older_checkpoint.sh ${CSM_PYTHON} ${CSM_MPIEXEC} --
                 ${csm} ${smoke} ${out}/older ${out}/np2/checkpoint_0002.h5 ${out}/np2/curve.csv)
set_tests_properties(run.restart_from_an_older_checkpoint PROPERTIES FIXTURES_REQUIRED smoke_np2
                     TIMEOUT 300 PROCESSORS 2)

# The explicit scheme (docs/explicit.md): central differences on the lumped mesh, every VE
# advancing its own DEM steps; rows every 5e-4 of strain, so the checkpoint of row 3 is at
# 1.5e-3, after the rate's smooth start. Rank-count independence and restarts as above.
rank_variant(explicit checkpoint_0003.h5 --set solver.scheme=explicit
             --set loading.inertial_number=1e-3 --set checkpoint.every=3)
# With the mesh's local damping, whose force is part of the state a restart continues from.
rank_variant(explicit_damped checkpoint_0003.h5 --set solver.scheme=explicit
             --set loading.inertial_number=1e-3 --set checkpoint.every=3
             --set solver.local_damping=0.7)

# With settled rows: the platen stops at every row and the damped mesh settles, so each
# checkpoint is taken at rest on a row's strain. The smoke's 60-grain VEs take 3500-5800 macro
# steps to settle under 1e-3 (1500-2600 under 1e-2), so these runs settle to 1e-2, over 5 rows.
rank_variant(explicit_settled checkpoint_0003.h5 --set solver.scheme=explicit
             --set loading.inertial_number=1e-3 --set checkpoint.every=3
             --set solver.settle_rows=true --set solver.residual_rtol=1e-2
             --set loading.final_axial_strain=0.0025)
# A settled run's checkpoint is at rest on a row: a restart cannot go on moving from it.
add_test(NAME run.explicit_settled_restart_cannot_stop_settling
         COMMAND ${csm} run ${smoke} --out ${out}/settled_then_moving
                 --restart ${out}/explicit_settled_np2/checkpoint_0003.h5
                 --set solver.scheme=explicit --set loading.inertial_number=1e-3)
add_test(NAME run.explicit_settled_restart_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/settled_then_moving)
set_tests_properties(run.explicit_settled_restart_clean PROPERTIES
                     FIXTURES_SETUP settled_then_moving)
set_tests_properties(run.explicit_settled_restart_cannot_stop_settling PROPERTIES
                     FIXTURES_REQUIRED "explicit_settled_np2;settled_then_moving"
                     PASS_REGULAR_EXPRESSION "written for another specimen, .*solver.settle_rows")
# Nor change the mesh's mass, which the checkpoint's dt and density were measured with.
add_test(NAME run.explicit_restart_cannot_change_the_mesh_mass
         COMMAND ${csm} run ${smoke} --out ${out}/rescaled_mesh
                 --restart ${out}/explicit_np2/checkpoint_0003.h5
                 --set solver.scheme=explicit --set loading.inertial_number=1e-3
                 --set checkpoint.every=3 --set solver.mesh_mass_scale=0.25)
set_tests_properties(run.explicit_restart_cannot_change_the_mesh_mass PROPERTIES
                     FIXTURES_REQUIRED explicit_np2
                     PASS_REGULAR_EXPRESSION "written for another specimen, .*solver.mesh_mass_scale")

csm_scale_time_limits()
