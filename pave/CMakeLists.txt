# The certified paving of a slice: a window cut into cells proven inside or outside the workspace,
# or undecided (pave.hpp). Its result type and JSON are the report library's (report/paving.hpp).
add_library(catena_pave STATIC
  src/pave.cpp
  src/equilibrium_direction.cpp
  src/undecided_reach.cpp
)
add_library(catena::pave ALIAS catena_pave)
target_include_directories(catena_pave PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_pave PUBLIC catena_flags catena::interval catena::solvers catena::robots catena::report
                      catena::workspace catena::verify Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
catena_precompile(catena_pave ${CATENA_PCH_REPORT})
