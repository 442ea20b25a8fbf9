add_executable(bench_ik_enum bench_ik_enum.cpp)
target_link_libraries(bench_ik_enum PRIVATE catena_flags catena::robots)
