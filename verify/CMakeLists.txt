# verify/: re-proves a workspace report from the robot file alone (docs/verify.md).
# One source per scalar and cable count (the pieces of 8 cables in one more), so that the heavy
# instantiations compile in parallel and each under 2 GB of compiler memory.
add_library(catena_verify STATIC
  src/verify.cpp
  src/verify_interval.cpp
  src/verify_mpfr.cpp
  src/verify_interval_8.cpp
  src/verify_interval_8_piece.cpp
  src/verify_mpfr_8.cpp
  src/verify_mpfr_8_piece.cpp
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
# The MPFR instantiations spend their run time in MPFR itself: at -O1 they compile in a quarter
# less time and verify as fast.
set_source_files_properties(src/verify_mpfr.cpp src/verify_mpfr_8.cpp src/verify_mpfr_8_piece.cpp
                            PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
