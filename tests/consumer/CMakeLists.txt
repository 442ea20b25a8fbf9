# The CMake package as another project sees it: `cmake --install` of this build into a prefix,
# then tests/consumer/project configured with find_package(catena), built and run (run.cmake).
if(NOT CATENA_INSTALL OR NOT TARGET catena)
  return()
endif()
add_test(NAME cmake_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/project -DGENERATOR=${CMAKE_GENERATOR}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DCLI=$<TARGET_FILE:catena>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set_tests_properties(cmake_package_consumer PROPERTIES TIMEOUT 900 RESOURCE_LOCK install_prefix)
