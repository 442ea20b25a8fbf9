# Independent computations the tests compare the library with (redundant_oracles.hpp).
add_library(catena_test_oracles STATIC redundant_oracles.cpp)
target_include_directories(catena_test_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catena_test_oracles PUBLIC catena_flags catena::robots catena::solvers)
catena_test_optimize(catena_test_oracles)
