if(TARGET catena::robots)
  add_executable(bench_ik bench_ik.cpp)
  target_link_libraries(bench_ik PRIVATE catena_flags catena::robots)
endif()
