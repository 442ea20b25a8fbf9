# Another project that uses the installed catena package: find_package and catena::workspace.
cmake_minimum_required(VERSION 3.25)
project(catena_consumer LANGUAGES CXX)
find_package(catena CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE catena::workspace catena::verify)
target_compile_definitions(consumer PRIVATE ROBOTS_DIR="${catena_ROBOTS_DIR}")
