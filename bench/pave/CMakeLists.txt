add_executable(bench_pave bench_pave.cpp)
target_link_libraries(bench_pave PRIVATE catena_flags catena::pave catena::verify)
target_compile_definitions(bench_pave PRIVATE CATENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
