# Generic solvers: they know systems of equations, not cables. One source file per line.
add_library(catena_solvers STATIC
  src/kinsol.cpp
  src/expression.cpp
)
add_library(catena::solvers ALIAS catena_solvers)
target_include_directories(catena_solvers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_solvers PUBLIC
  catena_flags
  catena::interval
  catena_sundials
  OpenMP::OpenMP_CXX
)
