# The workspace tracer (paper section III): extremal poses, continuation, completion, crossings,
# singular curves, regions: the report they produce (report/).
add_library(catena_workspace STATIC
  src/geometry.cpp
  src/ideal.cpp
  src/regions.cpp
  src/tracer.cpp
  src/trace_request.cpp
  src/trace_extremal.cpp
  src/trace_continuation.cpp
  src/trace_crossings.cpp
  src/trace_singular.cpp
  src/trace_fold_ends.cpp
  src/trace_regions.cpp
  src/redundant_tracer.cpp
  src/redundant_extremal.cpp
  src/redundant_roles.cpp
  src/redundant_classify.cpp
  src/redundant_kkt.cpp
  src/redundant_kkt_1.cpp
  src/redundant_kkt_2.cpp
  src/redundant_crossings.cpp
)
add_library(catena::workspace ALIAS catena_workspace)
target_include_directories(catena_workspace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_workspace PUBLIC catena_flags catena::interval catena::solvers catena::robots catena::report
                      nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
catena_precompile(catena_workspace ${CATENA_PCH_REPORT})
