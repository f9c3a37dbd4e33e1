# Faults injected into whole runs of the smoke scene through the csm executable: damaged
# checkpoints, VEs that fail, a full disk, SIGKILL of the job and of a worker. Each test takes
# seconds; the campaign about a minute and a half (5 kills; jobs/fault-campaign.sh runs more).
set(smoke ${PROJECT_SOURCE_DIR}/config/scenes/smoke.yaml)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(csm $<TARGET_FILE:csm>)
set(reference ${CMAKE_BINARY_DIR}/tests/run/np1)

# Three flipped bytes in each of 8 datasets spread over a checkpoint: every restart refused (exit 2).
add_test(NAME faults.flipped_checkpoint_refused
         COMMAND ${CSM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/flip_datasets.py checkpoint ${csm} ${smoke}
                 ${CMAKE_BINARY_DIR}/tests/run/np2/checkpoint_0002.h5 ${out}/flipped --sample 8)
set_tests_properties(faults.flipped_checkpoint_refused PROPERTIES FIXTURES_REQUIRED smoke_np2 TIMEOUT 120)
# The same in 4 of the datasets tools/fields reads of a run's fields.h5 (the mesh, the last step).
add_test(NAME faults.flipped_fields_refused
         COMMAND ${CSM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/flip_datasets.py fields ${PROJECT_SOURCE_DIR}/tools/fields
                 ${reference} ${out}/flipped_fields --sample 4)
set_tests_properties(faults.flipped_fields_refused PROPERTIES FIXTURES_REQUIRED smoke_np1 TIMEOUT 120)

# A VE that throws, or answers NaN, after the smoke scene passes 0.15 %: the checkpoint of the last committed step, and a restart from it
# that ends like the uninterrupted run.
foreach(kind throw nan)
  add_test(NAME faults.ve_${kind}_keeps_last_step
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ve_failure.sh ${CSM_MPIEXEC} -- ${kind} 2 ${csm} ${smoke}
                   ${out}/ve_${kind} ${reference})
  set_tests_properties(faults.ve_${kind}_keeps_last_step PROPERTIES FIXTURES_REQUIRED smoke_np1 TIMEOUT 120
                       PROCESSORS 2)
endforeach()

# SIGKILL of the job at 5 random moments (one inside a checkpoint write) and of one worker,
# on a 19-step variant of the smoke scene with a checkpoint at every step.
add_test(NAME faults.kill_campaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_campaign.sh ${CSM_MPIEXEC} -- ${csm} ${smoke} ${out}/campaign 5
                 --set solver.initial_increment=2.5e-4 --set solver.max_increment=2.5e-4 --set checkpoint.every=1)
set_tests_properties(faults.kill_campaign PROPERTIES TIMEOUT 400 PROCESSORS 2)

# A file-size limit below a checkpoint's size, on 1 and 2 ranks: a clear error naming the file
# and the bytes, the previous checkpoint left intact, and a restart from it that completes.
foreach(np 1 2)
  add_test(NAME faults.disk_full_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh ${CSM_MPIEXEC} -- ${np} ${csm} ${smoke}
                   ${out}/disk_full_np${np} ${reference})
  set_tests_properties(faults.disk_full_np${np} PROPERTIES FIXTURES_REQUIRED smoke_np1 TIMEOUT 120 PROCESSORS 2)
endforeach()

# Hostile files (issue 37): 3 variants of each kind of file csm reads (a checkpoint, a
# prepared-VE cache, fields.h5, a scene, a path file), spread over the full list of
# jobs/fuzz-inputs.sh, each refused with one message naming the file or run to completion, under
# a 1 GiB address-space and a 10 s limit. About 20 s. Under the sanitizers without the
# address-space limit (AddressSanitizer reserves terabytes of shadow address space at start,
# which the limit refuses) and with the time limit scaled as the tests' TIMEOUTs.
set(hostile_limits)
if(CSM_SANITIZE)
  math(EXPR hostile_seconds "10 * ${CSM_SANITIZE_TIME_SCALE}")
  set(hostile_limits --memory 0 --seconds ${hostile_seconds})
endif()
add_test(NAME faults.hostile_inputs
         COMMAND ${CSM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.py ${csm} ${PROJECT_SOURCE_DIR}/tools/fields
                 ${out}/hostile --sample 3 ${hostile_limits})
set_tests_properties(faults.hostile_inputs PROPERTIES TIMEOUT 180)
csm_scale_time_limits()
