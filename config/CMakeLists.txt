# csm_config: the scene format and its loader (yaml-cpp). Depends on nothing else of csm.
add_library(csm_config INTERFACE)
target_include_directories(csm_config INTERFACE ${PROJECT_SOURCE_DIR})
