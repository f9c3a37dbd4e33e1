# comm tests: unit tests (one process) and MPI runs of the farm driver on 1, 2 and 3 ranks.
add_executable(comm_unit_tests MpiTestMain.cpp ResponseRecordTest.cpp GpPartitionTest.cpp CheckpointTest.cpp
                               LocalFarmTest.cpp MpiFarmSelfTest.cpp MacroCheckpointTest.cpp
                               SceneMemoryTest.cpp)
target_link_libraries(comm_unit_tests PRIVATE csm_comm csm_app GTest::gtest)
target_compile_definitions(comm_unit_tests PRIVATE CSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(comm_unit_tests PROPERTIES TIMEOUT 60 LABELS comm DISCOVERY_TIMEOUT 60)

add_executable(comm_farm_driver FarmDriver.cpp)
target_link_libraries(comm_farm_driver PRIVATE csm_comm CLI11::CLI11)

set(run_dir ${CMAKE_CURRENT_BINARY_DIR}/farm_runs)
file(MAKE_DIRECTORY ${run_dir})
set(driver $<TARGET_FILE:comm_farm_driver>)

# A driver run on NP ranks writing NAME.txt; extra arguments go to the driver.
function(farm_run name np)
  add_test(NAME comm_${name} COMMAND ${CSM_MPIEXEC} -np ${np} ${driver} --out ${run_dir}/${name}.txt ${ARGN})
  set_tests_properties(comm_${name} PROPERTIES TIMEOUT 60 LABELS "comm;mpi" FIXTURES_SETUP ${name}
                       FIXTURES_REQUIRED comm_clean PROCESSORS ${np})
endfunction()

# Passes if the results of runs A and B are the same bytes.
function(farm_same a b)
  add_test(NAME comm_same_${a}_${b} COMMAND ${CMAKE_COMMAND} -E compare_files ${run_dir}/${a}.txt ${run_dir}/${b}.txt)
  set_tests_properties(comm_same_${a}_${b} PROPERTIES FIXTURES_REQUIRED "${a};${b}" LABELS comm)
endfunction()

# A driver run that must fail with stderr matching EXPECT, within a few seconds.
function(farm_failure name np expect)
  set(command ${CSM_MPIEXEC} -np ${np} ${driver} --out ${run_dir}/${name}.txt ${ARGN})
  string(REPLACE ";" "\\;" command "${command}")
  add_test(NAME comm_${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=${command} -DEXPECT=${expect} -DTIMEOUT=30
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake)
  set_tests_properties(comm_${name} PROPERTIES TIMEOUT 40 LABELS "comm;mpi" FIXTURES_REQUIRED comm_clean
                       PROCESSORS ${np})
endfunction()

add_test(NAME comm_clean_runs COMMAND ${CMAKE_COMMAND} -E rm -f ${run_dir}/ckpt_step3.h5 ${run_dir}/ckpt_step3.h5.tmp
                                      ${run_dir}/truncated.h5 ${run_dir}/tiny_step2.h5)
set_tests_properties(comm_clean_runs PROPERTIES FIXTURES_SETUP comm_clean LABELS comm)

# Rank-count and migration independence: bit-identical results.
farm_run(np1 1)
farm_run(np2_static 2)
farm_run(np2_rotate 2 --rotate)
farm_run(np3_rotate 3 --rotate)
farm_run(np3_rebalance 3 --threshold 1.0 --cost 2e-4)
set_tests_properties(comm_np3_rebalance PROPERTIES PASS_REGULAR_EXPRESSION "rebalance after load step [0-9]+: .*moved [1-9]")
foreach(run np2_static np2_rotate np3_rotate np3_rebalance)
  farm_same(np1 ${run})
endforeach()

# Waiting workers do not spin: over 3 s of master idling, each uses well under 0.5 s of CPU.
farm_run(idle_np3 3 --idle 3 --max-idle-cpu 0.5)

# Step cuts on a non-converged point, rank-count independent too.
farm_run(cut_np1 1 --failure not-converged --failure-gp 5 --failure-level 1.2e-3)
farm_run(cut_np3 3 --failure not-converged --failure-gp 5 --failure-level 1.2e-3 --rotate)
set_tests_properties(comm_cut_np1 PROPERTIES PASS_REGULAR_EXPRESSION "step 1 cut to increment")
farm_same(cut_np1 cut_np3)

# Checkpoint after step 3 on 2 ranks; restarts on 3 and on 1 end like the uninterrupted run.
farm_run(ckpt_np2 2 --rotate --checkpoint-at 3 --checkpoint ${run_dir}/ckpt_step3.h5)
farm_run(restart_np3 3 --restart ${run_dir}/ckpt_step3.h5)
farm_run(restart_np1 1 --restart ${run_dir}/ckpt_step3.h5)
set_tests_properties(comm_restart_np3 comm_restart_np1 PROPERTIES FIXTURES_REQUIRED "comm_clean;ckpt_np2")
farm_same(np1 ckpt_np2)
farm_same(np1 restart_np3)
farm_same(np1 restart_np1)

# Failures: a worker's exception, a hung worker (the watchdog), a truncated checkpoint.
farm_failure(raise_np2 2 "gp 23 [(]rank 1[)] failed at load step [0-9]+: injected failure" --failure raise --failure-gp 23
             --failure-level 5e-3)
farm_failure(hang_np2 2 "csm watchdog: no progress" --failure hang --failure-gp 23 --failure-level 5e-3 --watchdog 3)
# The same on the master's own share (gp 0 is on rank 0), on 3 ranks.
farm_failure(raise_master_np3 3 "gp 0 [(]rank 0[)] failed at load step [0-9]+: injected failure" --failure raise
             --failure-gp 0 --failure-level 5e-3)
farm_failure(hang_master_np3 3 "csm watchdog: no progress for 3.0 s while evaluating" --failure hang --failure-gp 0
             --failure-level 5e-3 --watchdog 3)
add_test(NAME comm_truncate_checkpoint
         COMMAND ${CSM_PYTHON} -c "import shutil,os,sys; shutil.copy(sys.argv[1], sys.argv[2]); os.truncate(sys.argv[2], os.path.getsize(sys.argv[2]) // 2)"
                 ${run_dir}/ckpt_step3.h5 ${run_dir}/truncated.h5)
set_tests_properties(comm_truncate_checkpoint PROPERTIES FIXTURES_REQUIRED "comm_clean;ckpt_np2"
                     FIXTURES_SETUP truncated LABELS comm)
farm_failure(restart_truncated_np2 2 "truncated" --restart ${run_dir}/truncated.h5)
set_tests_properties(comm_restart_truncated_np2 PROPERTIES FIXTURES_REQUIRED "comm_clean;truncated")

# Fewer gps than ranks: a rank without points still takes part in the collective checkpoint.
farm_run(tiny_np1 1 --gps 2)
farm_run(tiny_ckpt_np3 3 --gps 2 --rotate --checkpoint-at 2 --checkpoint ${run_dir}/tiny_step2.h5)
farm_run(tiny_restart_np2 2 --gps 2 --restart ${run_dir}/tiny_step2.h5)
set_tests_properties(comm_tiny_restart_np2 PROPERTIES FIXTURES_REQUIRED "comm_clean;tiny_ckpt_np3")
farm_same(tiny_np1 tiny_ckpt_np3)
farm_same(tiny_np1 tiny_restart_np2)

csm_scale_time_limits()
