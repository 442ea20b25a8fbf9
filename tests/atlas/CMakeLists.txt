# catena atlas: alone, under mpirun -n 2, rerun, killed and resumed, and bad SPECs.
if(TARGET catena)
  catena_test(test_atlas SOURCES test_atlas.cpp LIBS nlohmann_json::nlohmann_json)
  target_include_directories(test_atlas PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(test_atlas PRIVATE CATENA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_atlas catena)
endif()
