add_library(catena_solvers INTERFACE)
add_library(catena::solvers ALIAS catena_solvers)
target_include_directories(catena_solvers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_solvers INTERFACE catena::interval)
