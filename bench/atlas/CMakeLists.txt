if(TARGET catena)
  add_executable(bench_atlas bench_atlas.cpp)
  target_link_libraries(bench_atlas PRIVATE catena_flags)
  target_compile_definitions(bench_atlas PRIVATE CATENA_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                 CATENA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(bench_atlas catena)
endif()
