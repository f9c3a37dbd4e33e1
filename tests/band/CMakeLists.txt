# The band scene end to end (issues 5 and 6): a 2-rank run through the peak into softening,
# checked for a drop of q after the peak and a localised, inclined band; a restart from the
# first checkpoint after the peak on 1 rank that must give the same curve bit for bit; and the
# report page with its band section. The folder's tests take about 60 s on 2 cores.
set(scene ${PROJECT_SOURCE_DIR}/config/scenes/band.yaml)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(csm $<TARGET_FILE:csm>)
set(tools ${PROJECT_SOURCE_DIR}/tools)

add_test(NAME band.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/np2 ${out}/restart_np1)
set_tests_properties(band.clean PROPERTIES FIXTURES_SETUP band_clean)

add_test(NAME band.run_np2 COMMAND ${CSM_MPIEXEC} -np 2 ${csm} run ${scene} --out ${out}/np2)
set_tests_properties(band.run_np2 PROPERTIES FIXTURES_REQUIRED band_clean FIXTURES_SETUP band_run
                     TIMEOUT 300 PROCESSORS 2)

# q at the end at least 15 % below the peak; band inclination to the horizontal in [30, 75] deg
# (why these numbers: docs/band-scene.md).
add_test(NAME band.softens_and_localises
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_band.sh ${tools} ${out}/np2 0.15 30 75)
set_tests_properties(band.softens_and_localises PROPERTIES FIXTURES_REQUIRED band_run
                     ENVIRONMENT MPLBACKEND=Agg TIMEOUT 120)

add_test(NAME band.restart_after_peak_np1
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_after_peak.sh ${CSM_MPIEXEC} -- 1 ${csm}
                 ${scene} ${out}/restart_np1 ${out}/np2)
set_tests_properties(band.restart_after_peak_np1 PROPERTIES FIXTURES_REQUIRED band_run
                     TIMEOUT 300 PROCESSORS 2)

add_test(NAME band.report_has_band
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_report.sh ${tools} ${out}/np2)
set_tests_properties(band.report_has_band PROPERTIES FIXTURES_REQUIRED band_run
                     ENVIRONMENT MPLBACKEND=Agg TIMEOUT 180)

# The band run in equilibrium, checked independently: tools/check_equilibrium recomputes the
# residual ratio of every step from fields.h5 (through the peak and the drop, bonds breaking)
# and holds each row to the scene's tolerance (residual_rtol 1e-3, residual_atol 400 N/m).
add_test(NAME band.in_equilibrium
         COMMAND ${CSM_PYTHON} ${tools}/check_equilibrium ${out}/np2 --rtol 1e-3 --atol 400
                 --out ${out}/np2_check)
set_tests_properties(band.in_equilibrium PROPERTIES FIXTURES_REQUIRED band_run TIMEOUT 120)

csm_scale_time_limits()
