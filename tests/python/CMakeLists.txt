# The Python module's tests (pytest), one ctest test per file, against the module of this build
# (PYTHONPATH names it, whatever csm.pth the user's site-packages holds), each in its own
# temporary folder (pytest empties it at the start).
if(NOT TARGET _csm)
  return()
endif()
file(GLOB CSM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${CSM_PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${CSM_PYTHON} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${name} ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CSM_PYTHON_DIR}:${PROJECT_SOURCE_DIR}/tools;CSM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
# tools/install-python-path as setup.sh runs it, into a fresh home: then Debian's python3, with
# no PYTHONPATH, imports this build's module and csmtools.
set(home ${CMAKE_CURRENT_BINARY_DIR}/home)
add_test(NAME python.install_path
         COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH HOME=${home} PYTHONNOUSERSITE=
                 bash -c "rm -rf '${home}' && mkdir '${home}' && bash '${PROJECT_SOURCE_DIR}/tools/install-python-path' '${PROJECT_BINARY_DIR}' && cd / && /usr/bin/python3 -c 'import csm, csmtools; print(csm.__file__)' | grep -qx '${CSM_PYTHON_DIR}/csm/__init__.py'")

# Under the sanitizers Debian's python3, which is not instrumented, can load the instrumented
# module only with the ASan runtime preloaded (it must come first), and libstdc++ with it: ASan
# finds the __cxa_throw it wraps when it starts, and without libstdc++ loaded by then the first
# C++ exception (a SceneError) aborts in ASan's own CHECK. LeakSanitizer is off there:
# the interpreter leaves its objects to the exit, and every allocation the module makes has the
# interpreter's frames on its stack, so no suppression could tell the two apart.
if(CSM_SANITIZE)
  foreach(runtime asan stdc++)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${runtime}.so
                    OUTPUT_VARIABLE ${runtime}_path OUTPUT_STRIP_TRAILING_WHITESPACE)
  endforeach()
  get_property(python_tests DIRECTORY PROPERTY TESTS)
  set_property(TEST ${python_tests} APPEND PROPERTY ENVIRONMENT
               "LD_PRELOAD=${asan_path}:${stdc++_path}")
  set_property(TEST ${python_tests} PROPERTY ENVIRONMENT_MODIFICATION
               "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()

csm_scale_time_limits()
