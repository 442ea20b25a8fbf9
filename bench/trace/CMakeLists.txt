add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE catena_flags catena::workspace catena::robots)
target_compile_definitions(bench_trace PRIVATE CATENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
