# csm_config: the scene format and its loader (yaml-cpp). Depends on nothing else of csm.
add_library(csm_config SceneConstraints.cpp SceneError.cpp SceneOverrides.cpp SceneReader.cpp
                       SceneWriter.cpp)
target_include_directories(csm_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_config PRIVATE yaml-cpp)
