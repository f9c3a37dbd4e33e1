# The Python module's tests (pytest), one ctest test per file, against the module of this build
# (PYTHONPATH names it, whatever csm.pth the user's site-packages holds).
if(NOT TARGET _csm)
  return()
endif()
file(GLOB CSM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${CSM_PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${CSM_PYTHON} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CSM_PYTHON_DIR}:${PROJECT_SOURCE_DIR}/tools;CSM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
