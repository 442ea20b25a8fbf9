if(TARGET catena::verify)
  add_executable(bench_verify bench_verify.cpp)
  target_link_libraries(bench_verify PRIVATE catena_flags catena::verify catena::workspace)
endif()
