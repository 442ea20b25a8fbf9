# verify/: re-proves a workspace report from the robot file alone (docs/verify.md).
# One source per scalar, so that the two heavy instantiations compile in parallel.
add_library(catena_verify STATIC
  src/verify.cpp
  src/verify_interval.cpp
  src/verify_mpfr.cpp
  src/verify_interval_8.cpp
  src/verify_mpfr_8.cpp
  src/compare.cpp
  src/whole.cpp
  src/whole_topology.cpp
  src/whole_regions.cpp
  src/whole_branches.cpp
  src/cell_proof.cpp
  src/paving.cpp
)
add_library(catena::verify ALIAS catena_verify)
target_include_directories(catena_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_verify PUBLIC catena_flags catena::interval catena::solvers catena::robots
                      catena::report nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
catena_precompile(catena_verify ${CATENA_PCH_REPORT})
