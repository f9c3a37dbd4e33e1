# csm_macro: plane-strain Q8 FEM, PETSc SNES, load stepping. Never includes micro/.
add_library(csm_macro INTERFACE)
target_include_directories(csm_macro INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_macro INTERFACE Eigen3::Eigen PkgConfig::PETSC)
